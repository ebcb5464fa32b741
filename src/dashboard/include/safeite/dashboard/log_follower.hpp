#pragma once
// Follows a trial log (docs/robot-bridge.md section 8) while another process appends to it.
//
// The adaptation holds an exclusive flock on its log; the follower never takes any lock: it opens
// the file read-only, reads the bytes appended since its last call from a remembered offset, and
// keeps a partial last line for the next call. A log truncated (shorter than the offset), replaced
// (another inode) or rewritten in place (its first bytes changed) is read again from the start,
// and the generation number goes up so that clients know to drop what they had.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace safeite::dashboard {

struct LogState {
  std::uint64_t generation = 0;        // +1 whenever the file was truncated, replaced or vanished
  bool exists = false;                 // the file could be opened
  nlohmann::json header;               // the header line, or null before it arrived
  std::vector<nlohmann::json> trials;  // valid trial lines in order (numbers 1, 2, ...)
  nlohmann::json summary;              // the summary line (without "type"), or null
  std::vector<std::string> problems;   // bad lines, skipped ("line 7: ..."); at most 20 kept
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
  void take_line(const std::string& line);

  std::string path_;
  LogState state_;
  std::uint64_t offset_ = 0;  // bytes consumed (complete lines + pending)
  std::uint64_t inode_ = 0;
  std::uint64_t device_ = 0;
  std::string prefix_;   // the first bytes read, to notice an in-place rewrite
  std::string pending_;  // a partial last line
  int line_number_ = 0;
};

}  // namespace safeite::dashboard
