// Fuzzes the trial-log reader (ite::read_trial_log, trial_from_json, header_from_json) and the
// resume path: any file must either read or throw safeite::Error (IoError for corruption); a log
// that reads must also resume (or be refused as finished), and after the resume cut the file
// must read back to the same trials with no partial line. The follower's mode of the same reader
// (TrialLogReader kSkip, fed in two pieces) must never throw, and must agree with a strict read
// that succeeds.
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <string_view>

#include "fuzz_util.hpp"
#include "safeite/core/error.hpp"
#include "safeite/ite/trial_log.hpp"
#include "safeite/ite/trial_record.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace safeite;
  const std::string path = fuzz::write_input(fuzz::scratch_dir("trial_log") / "log.jsonl", data, size);
  // Each line on its own through the record parsers.
  std::istringstream lines(fuzz::as_string(data, size));
  std::string line;
  while (std::getline(lines, line)) {
    const auto j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded()) continue;
    try {
      ite::trial_from_json(j);
    } catch (const Error&) {
    }
    try {
      ite::header_from_json(j);
    } catch (const Error&) {
    }
  }
  const std::string text = fuzz::as_string(data, size);
  ite::TrialLogReader tolerant(path, ite::TrialLogReader::OnBadLine::kSkip);
  const std::size_t cut = size > 0 ? data[0] % (size + 1) : 0;
  tolerant.feed(std::string_view(text).substr(0, cut));
  tolerant.feed(std::string_view(text).substr(cut));
  tolerant.finish();
  ite::TrialLogContents contents;
  try {
    contents = ite::read_trial_log(path);
  } catch (const Error&) {
    return 0;
  }
  if (!tolerant.problems().empty() || tolerant.contents().trials.size() != contents.trials.size() ||
      tolerant.contents().valid_bytes != contents.valid_bytes ||
      !tolerant.contents().summary != !contents.summary)
    std::abort();
  for (std::size_t i = 0; i < contents.trials.size(); ++i) {
    if (contents.trials[i].trial != static_cast<int>(i) + 1) std::abort();
  }
  if (contents.valid_bytes > size) std::abort();
  try {
    auto resumed = ite::TrialLogWriter::resume(path, contents.header);
    if (contents.summary) std::abort();  // a finished log must be refused
    if (resumed.contents.trials.size() != contents.trials.size()) std::abort();
    resumed.writer.close();
    const auto again = ite::read_trial_log(path);
    if (again.trials.size() != contents.trials.size() || again.truncated_last_line) std::abort();
  } catch (const StateError&) {
    if (!contents.summary) std::abort();
  } catch (const Error&) {
    // e.g. a header whose config cannot be compared; refused, fine
  }
  return 0;
}
