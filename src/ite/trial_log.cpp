#include "safeite/ite/trial_log.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <utility>

#include "safeite/core/error.hpp"

namespace safeite::ite {

using nlohmann::json;

namespace {

// An exclusive, non-blocking lock on the log file (released when the fd closes).
int lock_log(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw IoError(path + ": cannot open trial log: " + std::strerror(errno));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int saved = errno;
    ::close(fd);
    if (saved == EWOULDBLOCK) throw IoError(path + ": trial log is in use by another process");
    throw IoError(path + ": cannot lock trial log: " + std::strerror(saved));
  }
  return fd;
}

// A resume continues the trials (no summary yet) or the re-runs of the plan: the header's, or for a
// log from before re-validation the resuming run's. The re-runs recorded must fit that plan.
void check_reruns_continue(const std::string& path, const TrialLogContents& contents,
                           const LogHeader& expected) {
  const RevalidationPlan plan =
      contents.header.revalidation.value_or(expected.revalidation.value_or(RevalidationPlan::off()));
  for (const RerunRecord& r : contents.reruns) {
    if (r.rerun > plan.total() || r.noise != plan.is_noisy(r.rerun)) {
      throw IoError(path + ": cannot resume: the log's re-run " + std::to_string(r.rerun) + " (" +
                    (r.noise ? "noisy" : "noise-free") + ") does not fit this run's re-validation (" +
                    plan.text() + ")");
    }
  }
  if (log_is_finished(contents, plan)) {
    const std::size_t n = contents.reruns.size();
    throw StateError(path + ": cannot resume: the run is finished (the log ends with its summary" +
                     (n > 0 ? " and its " + std::to_string(n) + (n == 1 ? " re-run" : " re-runs") : "") +
                     ")");
  }
}

}  // namespace

bool log_is_finished(const TrialLogContents& contents, const RevalidationPlan& plan_if_absent) {
  if (!contents.summary) return false;
  const RevalidationPlan plan = contents.header.revalidation.value_or(plan_if_absent);
  const bool gait = std::any_of(contents.trials.begin(), contents.trials.end(),
                                [](const TrialRecord& t) { return t.ok && t.safe; });
  return !gait || static_cast<int>(contents.reruns.size()) >= plan.total();
}

TrialLogContents read_trial_log(const std::string& path) {
  TrialLogReader reader(path, TrialLogReader::OnBadLine::kThrow);
  reader.feed(io::read_file(path));
  reader.finish();
  return std::move(reader).take_contents();
}

TrialLogWriter::TrialLogWriter(io::JsonLinesWriter writer, int lock_fd, int next_trial, bool finished,
                               int next_rerun)
    : writer_(std::move(writer)),
      lock_fd_(lock_fd),
      next_trial_(next_trial),
      finished_(finished),
      next_rerun_(next_rerun) {}

TrialLogWriter::TrialLogWriter(TrialLogWriter&& other) noexcept
    : writer_(std::move(other.writer_)),
      lock_fd_(std::exchange(other.lock_fd_, -1)),
      next_trial_(other.next_trial_),
      finished_(other.finished_),
      next_rerun_(other.next_rerun_) {}

TrialLogWriter& TrialLogWriter::operator=(TrialLogWriter&& other) noexcept {
  if (this != &other) {
    close();
    writer_ = std::move(other.writer_);
    lock_fd_ = std::exchange(other.lock_fd_, -1);
    next_trial_ = other.next_trial_;
    finished_ = other.finished_;
    next_rerun_ = other.next_rerun_;
  }
  return *this;
}

TrialLogWriter::~TrialLogWriter() { close(); }

void TrialLogWriter::close() {
  writer_.close();
  if (lock_fd_ >= 0) ::close(std::exchange(lock_fd_, -1));
}

TrialLogWriter TrialLogWriter::create(const std::string& path, const LogHeader& header, bool overwrite) {
  const json line = to_json(header);  // validate before touching the file
  std::error_code ec;
  if (!overwrite && io::file_exists(path) && std::filesystem::file_size(path, ec) > 0 && !ec) {
    throw IoError(path + ": trial log already exists (resume it, or choose another path)");
  }
  const int lock = lock_log(path);
  try {
    io::JsonLinesWriter writer(path, /*truncate=*/true);
    writer.append(line);
    return TrialLogWriter(std::move(writer), lock, 1);
  } catch (...) {
    ::close(lock);
    throw;
  }
}

TrialLogWriter::Resumed TrialLogWriter::resume(const std::string& path, const LogHeader& expected) {
  if (!io::file_exists(path)) throw IoError(path + ": cannot resume: no such trial log");
  const int lock = lock_log(path);
  try {
    TrialLogContents contents = read_trial_log(path);
    const std::string mismatch = header_mismatch(contents.header, expected);
    if (!mismatch.empty())
      throw IoError(path + ": cannot resume: the log belongs to another run: " + mismatch);
    check_reruns_continue(path, contents, expected);
    if (contents.truncated_last_line) {
      // Cut the partial line so the file stays valid JSON lines before appending.
      if (::ftruncate(lock, static_cast<off_t>(contents.valid_bytes)) != 0 || ::fsync(lock) != 0) {
        throw IoError(path + ": cannot cut the incomplete last line: " + std::strerror(errno));
      }
    }
    io::JsonLinesWriter writer(path, /*truncate=*/false);
    const int next = static_cast<int>(contents.trials.size()) + 1;
    const int next_rerun = static_cast<int>(contents.reruns.size()) + 1;
    TrialLogWriter resumed(std::move(writer), lock, next, contents.summary.has_value(), next_rerun);
    return Resumed{std::move(resumed), std::move(contents)};
  } catch (...) {
    ::close(lock);
    throw;
  }
}

void TrialLogWriter::append_trial(const TrialRecord& record) {
  if (!writer_.is_open()) throw StateError("trial log: append_trial() on a closed log");
  if (finished_) throw StateError(path() + ": append_trial() after the summary");
  if (record.trial != next_trial_) {
    throw InvalidArgument(path() + ": trial " + std::to_string(record.trial) + " appended where trial " +
                          std::to_string(next_trial_) + " is next");
  }
  writer_.append(to_json(record));
  ++next_trial_;
}

void TrialLogWriter::append_rerun(const RerunRecord& record) {
  if (!writer_.is_open()) throw StateError("trial log: append_rerun() on a closed log");
  if (!finished_)
    throw StateError(path() + ": append_rerun() before the summary (re-runs follow the trials)");
  if (record.rerun != next_rerun_) {
    throw InvalidArgument(path() + ": re-run " + std::to_string(record.rerun) + " appended where re-run " +
                          std::to_string(next_rerun_) + " is next");
  }
  writer_.append(to_json(record));
  ++next_rerun_;
}

void TrialLogWriter::append_summary(const json& summary) {
  if (!writer_.is_open()) throw StateError("trial log: append_summary() on a closed log");
  if (finished_) throw StateError(path() + ": the summary is already written");
  if (!summary.is_object()) throw InvalidArgument("trial log summary must be a JSON object");
  json line = summary;
  line["type"] = "summary";
  writer_.append(line);
  finished_ = true;
}

}  // namespace safeite::ite
