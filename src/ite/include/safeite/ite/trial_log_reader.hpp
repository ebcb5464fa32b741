#pragma once
// The one reader of trial logs (the file is described in trial_log.hpp). It takes the file's
// bytes in order, in as many pieces as they come: all at once for read_trial_log and a resume,
// piece by piece for the dashboard's follower of a log that is being written. Both apply the same
// rules to each complete line (header first and once, trial numbers consecutive from 1, records
// that validate, nothing after the summary but its re-runs: "revalidation" lines numbered from 1, each
// of a safe trial of the log, at most as many as the header's plan, in its order) and keep a partial last
// line for later. They differ only in what a bad line does:
//   kThrow: IoError "<path>: line N: <problem>" (a log to resume or to draw results from);
//   kSkip:  the line is left out and "line N: <problem>" recorded (a viewer never stops on a log
//           it does not write); lines of an unknown type are ignored (a newer writer's additions).

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "safeite/ite/trial_record.hpp"

namespace safeite::ite {

struct TrialLogContents {
  LogHeader header;
  std::vector<TrialRecord> trials;        // trial numbers 1, 2, ... in order
  std::optional<nlohmann::json> summary;  // the summary line (without "type"), if the run finished
  std::vector<RerunRecord> reruns;        // the re-validation after the summary, re-runs 1, 2, ...
  bool truncated_last_line = false;       // a partial last line (no newline) was ignored
  std::string warning;                    // says what was ignored, empty otherwise
  std::uint64_t valid_bytes = 0;          // length of the complete lines (where a resume continues)
};

class TrialLogReader {
 public:
  enum class OnBadLine { kThrow, kSkip };
  static constexpr std::size_t kMaxProblems = 20;  // kSkip keeps the first ones

  // `path` names the log in messages.
  explicit TrialLogReader(std::string path, OnBadLine on_bad_line = OnBadLine::kThrow);

  // The next bytes of the file: every line they complete is read, a partial last line kept.
  void feed(std::string_view bytes);
  // The end of the file: a partial last line is ignored (truncated_last_line and warning say so);
  // kThrow: IoError if there is no complete header line.
  void finish();
  // Forgets the partial last line (a follower giving up on an over-long line), recording `why`.
  void drop_partial_line(const std::string& why);

  const TrialLogContents& contents() const { return contents_; }
  TrialLogContents take_contents() && { return std::move(contents_); }
  bool has_header() const { return !header_line_.is_null(); }
  const nlohmann::json& header_line() const { return header_line_; }  // as logged; null before it
  const std::vector<nlohmann::json>& trial_lines() const { return trial_lines_; }  // one per trial
  const std::vector<nlohmann::json>& rerun_lines() const { return rerun_lines_; }  // one per re-run
  const std::vector<std::string>& problems() const { return problems_; }           // kSkip: "line N: ..."
  std::size_t partial_bytes() const { return partial_.size(); }
  int lines() const { return line_number_; }  // complete lines read
  const std::string& path() const { return path_; }

 private:
  void take_line(std::string_view text);  // one complete line, without its newline
  void take_object(nlohmann::json line);
  void bad_line(const std::string& problem);
  void take_rerun(nlohmann::json line);

  std::string path_;
  OnBadLine on_bad_line_;
  TrialLogContents contents_;
  nlohmann::json header_line_;
  std::vector<nlohmann::json> trial_lines_;
  std::vector<nlohmann::json> rerun_lines_;
  std::vector<std::string> problems_;
  std::string partial_;  // bytes after the last newline
  int line_number_ = 0;
};

}  // namespace safeite::ite
