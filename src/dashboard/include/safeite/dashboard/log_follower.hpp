#pragma once
// Follows a trial log (docs/robot-bridge.md section 8) while another process appends to it.
//
// The adaptation holds an exclusive flock on its log; the follower never takes any lock: it opens
// the file read-only, reads the bytes appended since its last call from a remembered offset, and
// hands them to the project's one trial-log reader (ite::TrialLogReader, which keeps a partial last
// line for the next call, skips bad lines and says which). A log truncated (shorter than the offset),
// replaced (another inode) or rewritten in place (its first bytes changed) is read again from the start, and
// the generation number goes up so that clients know to drop what they had.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "safeite/ite/trial_log_reader.hpp"

namespace safeite::dashboard {

struct LogState {
  explicit LogState(const std::string& path) : log(path, ite::TrialLogReader::OnBadLine::kSkip) {}

  std::uint64_t generation = 0;  // +1 whenever the file was truncated, replaced or vanished
  bool exists = false;           // the file could be opened
  // What the file holds so far: the header, the valid trials in order (as records and as logged),
  // the summary, and the bad lines skipped ("line 7: ..."; at most 20 kept).
  ite::TrialLogReader log;
  // The summary line (without "type"), or null.
  nlohmann::json summary() const { return log.contents().summary.value_or(nullptr); }
};

class LogFollower {
 public:
  explicit LogFollower(std::string path);

  // Reads what changed since the last call; returns true if the state changed.
  // Never throws for anything the file contains; a read error is recorded as a problem.
  bool poll();
  const LogState& state() const { return state_; }
  const std::string& path() const { return path_; }

 private:
  void reset(bool exists);

  std::string path_;
  LogState state_;
  std::uint64_t offset_ = 0;  // bytes consumed (complete lines + pending)
  std::uint64_t inode_ = 0;
  std::uint64_t device_ = 0;
  std::string prefix_;  // the first bytes read, to notice an in-place rewrite
};

}  // namespace safeite::dashboard
