#pragma once
// The bridge wire protocol (docs/robot-bridge.md): JSON lines, one request
// {"trial", "cell", "params", "descriptor"} answered by one line
// {"speed", "safety", "ok"[, "message"][, "trial"]}. A re-run of the recommended
// gait (re-validation) is the gait's trial request with "revalidation": k added,
// so a bridge that ignores the key runs the gait again and answers correctly. A bridge may first send
// an optional hello line {"hello": ..., "protocol": 1[, "robot": NAME]}.
// These functions are pure (no I/O) so every malformed answer is testable.

#include <cstddef>
#include <optional>
#include <string>

#include "safeite/ite/robot.hpp"

namespace safeite::ite {

// The protocol version this side speaks (the "protocol" key of a hello line).
inline constexpr int kBridgeProtocol = 1;

// One request line, without the trailing newline.
std::string encode_request(const TrialRequest& request);

// Parses the answer line to `request`. `safety_count` (>= 1) is how many safety
// values the map expects; a bare number is accepted as a one-element list.
// Unknown keys are ignored; an optional "trial" key must equal request.trial.
// A broken protocol throws RobotError "trial N: <problem>" (the session is out of
// step): not JSON, not an object, a hello, another trial's number, a missing or
// mistyped "ok", a missing "speed" or "safety" key, the wrong safety count.
// An answer whose structure is sound but whose measured values are unusable is a
// failed trial instead (ok = false, the session goes on): a speed or safety value
// that is NaN or Infinity (as Python's json.dumps writes them), beyond a double
// (1e999), not a number ("NaN" as a string, null) or outside speed_range() /
// safety_range() (robot.hpp); its message is "answer refused (<problem>): <the raw
// answer>", so the log keeps what the robot sent.
// ok = false answers need no speed/safety; their "message" is kept.
// Observation::wall_time is left at 0 (the caller measures it).
Observation parse_answer(const std::string& line, const TrialRequest& request, std::size_t safety_count);

// The request line of a re-run (noisy only: a bridge has no noise-free re-run, InvalidArgument):
// the gait's trial request and "revalidation": request.rerun.
std::string encode_request(const RerunRequest& request);
// The answer to a re-run, as parse_answer for its gait's trial (the answer's "trial", if present,
// is the gait's trial number); an optional "revalidation" key must equal request.rerun. Errors read
// "re-run K (trial N's gait): <problem>".
Observation parse_answer(const std::string& line, const RerunRequest& request, std::size_t safety_count);

struct BridgeHello {
  int protocol = 0;
  std::string robot;  // empty when the bridge did not name itself
};

// If `line` is a hello line (a JSON object with a "hello" key), returns it;
// otherwise nullopt. Throws RobotError if it is a hello with a missing or
// unsupported "protocol".
std::optional<BridgeHello> parse_hello(const std::string& line);

}  // namespace safeite::ite
