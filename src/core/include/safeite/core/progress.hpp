#pragma once
// A live one-line progress display on a terminal (stderr), silent otherwise.

#include <chrono>
#include <cstdio>
#include <string>

namespace safeite {

class ProgressLine {
 public:
  // `enabled`: draw at all (false e.g. for --quiet); drawing also needs stderr to be a terminal.
  explicit ProgressLine(bool enabled = true);
  ~ProgressLine();
  // Redraws the line with `text`, at most every `min_interval` seconds unless `force`.
  void update(const std::string& text, bool force = false);
  // Ends the line (newline) if anything was drawn.
  void finish();
  bool active() const { return active_; }

 private:
  bool active_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point last_{};
};

// "1h02m", "3m05s", "12s".
std::string format_duration(double seconds);

}  // namespace safeite
