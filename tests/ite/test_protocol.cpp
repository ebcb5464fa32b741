#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "safeite/core/error.hpp"
#include "safeite/ite/protocol.hpp"

using namespace safeite;
using namespace safeite::ite;

namespace {

TrialRequest request(int trial = 3) { return TrialRequest{trial, 42, {0.25, 0.5}, {0.1, 0.9}}; }

// The RobotError message for an answer, or "" if it parsed.
std::string error_of(const std::string& line, std::size_t safety_count = 1) {
  try {
    parse_answer(line, request(), safety_count);
  } catch (const RobotError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Protocol, RequestHasTheFixedKeys) {
  const auto line = nlohmann::json::parse(encode_request(request()));
  EXPECT_EQ(line["trial"], 3);
  EXPECT_EQ(line["cell"], 42);
  EXPECT_EQ(line["params"], nlohmann::json({0.25, 0.5}));
  EXPECT_EQ(line["descriptor"], nlohmann::json({0.1, 0.9}));
  EXPECT_EQ(line.size(), 4u);
  EXPECT_EQ(encode_request(request()).find('\n'), std::string::npos);
}

TEST(Protocol, RequestIsValidated) {
  TrialRequest bad = request();
  bad.params[1] = 1.5;
  EXPECT_THROW(encode_request(bad), InvalidArgument);
  bad = request(0);
  EXPECT_THROW(encode_request(bad), InvalidArgument);
  bad = request();
  bad.cell = -1;
  EXPECT_THROW(encode_request(bad), InvalidArgument);
}

TEST(Protocol, ParsesAGoodAnswer) {
  const Observation obs =
      parse_answer(R"({"speed": 0.12, "safety": [1.5, 0.25], "ok": true, "x": 1})", request(), 2);
  EXPECT_TRUE(obs.ok);
  EXPECT_DOUBLE_EQ(obs.speed, 0.12);
  ASSERT_EQ(obs.safety.size(), 2u);
  EXPECT_DOUBLE_EQ(obs.safety[1], 0.25);
}

TEST(Protocol, NumberForSafetyIsAOneElementList) {
  const Observation obs = parse_answer(R"({"speed": -0.01, "safety": 1.25, "ok": true})", request(), 1);
  ASSERT_EQ(obs.safety.size(), 1u);
  EXPECT_DOUBLE_EQ(obs.safety[0], 1.25);
  EXPECT_DOUBLE_EQ(obs.speed, -0.01);
}

TEST(Protocol, OkFalseNeedsNoMeasurements) {
  Observation obs = parse_answer(R"({"ok": false, "message": "operator abort"})", request(), 1);
  EXPECT_FALSE(obs.ok);
  EXPECT_EQ(obs.message, "operator abort");
  obs = parse_answer(R"({"ok": false})", request(), 1);
  EXPECT_FALSE(obs.ok);
  EXPECT_NE(obs.message.find("could not run"), std::string::npos);
}

TEST(Protocol, MatchingTrialEchoIsAccepted) {
  EXPECT_EQ(error_of(R"({"trial": 3, "speed": 0.1, "safety": [1], "ok": true})"), "");
}

TEST(Protocol, MalformedAnswersNameTheProblemAndTheTrial) {
  struct Case {
    std::string line;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"starting robot...", "not JSON (a bridge must write only protocol lines on stdout"},
      {"", "not JSON"},
      {"[1, 2]", "must be a JSON object, got a list"},
      {R"({"speed": 0.1, "safety": [1]})", "no \"ok\" key"},
      {R"({"speed": 0.1, "safety": [1], "ok": "yes"})", "\"ok\" must be true or false, got a string"},
      {R"({"safety": [1], "ok": true})", "no \"speed\" key"},
      {R"({"speed": 0.1, "ok": true})", "no \"safety\" key"},
      {R"({"speed": 0.1, "safety": [], "ok": true})", "\"safety\" has 0 values, expected 1"},
      {R"({"speed": 0.1, "safety": [1, 2], "ok": true})", "\"safety\" has 2 values, expected 1"},
      {R"({"speed": 0.1, "safety": [1], "ok": true, "message": 5})", "\"message\" must be a string"},
      {R"({"trial": 2, "speed": 0.1, "safety": [1], "ok": true})",
       R"(answer is for trial 2, expected 3 (bridge out of step): '{"trial": 2, "speed": 0.1)"},
      {R"({"trial": 1e999, "speed": 0.1, "safety": [1], "ok": true})", "expected 3 (bridge out of step)"},
      {R"({"speed": 0.1, "safety": [NaN, 1], "ok": true})", "\"safety\" has 2 values, expected 1"},
      {R"({"speed": NaN, "ok": true})", "no \"safety\" key"},
      {R"({"speed": NaN, "safety": [1], "ok": true)", "not JSON"},
      {R"({"speed": Nan, "safety": [1], "ok": true})", "not JSON"},
      {R"({"hello": "x", "protocol": 1})", "unexpected hello"},
  };
  for (const Case& c : cases) {
    const std::string what = error_of(c.line);
    EXPECT_NE(what.find(c.expected), std::string::npos) << "line " << c.line << " gave: " << what;
    EXPECT_EQ(what.rfind("trial 3: ", 0), 0u) << what;
  }
}

TEST(Protocol, Hello) {
  EXPECT_FALSE(parse_hello(R"({"speed": 1})").has_value());
  EXPECT_FALSE(parse_hello("garbage").has_value());
  const auto hello = parse_hello(R"({"hello": "safe-ite-bridge", "protocol": 1, "robot": "icub"})");
  ASSERT_TRUE(hello.has_value());
  EXPECT_EQ(hello->protocol, 1);
  EXPECT_EQ(hello->robot, "icub");
  EXPECT_THROW(parse_hello(R"({"hello": "x", "protocol": 2})"), RobotError);
  EXPECT_THROW(parse_hello(R"({"hello": "x"})"), RobotError);
}

TEST(Protocol, UnusableValuesAreAFailedTrialThatKeepsTheRawAnswer) {
  struct Case {
    std::string line;
    std::string problem;
  };
  const std::string digits400(400, '9');
  const std::vector<Case> cases = {
      {R"({"speed": NaN, "safety": [1], "ok": true})",
       R"("speed" is 'NaN', not a finite number (JSON has no NaN or Infinity))"},
      {R"({"speed": -Infinity, "safety": [1], "ok": true})", R"("speed" is '-Infinity', not a finite)"},
      {R"({"speed": 0.1, "safety": [Infinity], "ok": true})", R"("safety"[0] is 'Infinity', not a finite)"},
      {R"({"speed": 1e999, "safety": [1], "ok": true})",
       R"("speed" is '1e999', beyond the range of a double)"},
      {R"({"speed": )" + digits400 + R"(, "safety": [1], "ok": true})", R"(beyond the range of a double)"},
      {R"({"speed": 1e308, "safety": [1], "ok": true})", R"("speed" is 1e+308, outside [-100, 100] m/s)"},
      {R"({"speed": -100.5, "safety": [1], "ok": true})", R"("speed" is -100.5, outside [-100, 100] m/s)"},
      {R"({"speed": "NaN", "safety": [1], "ok": true})", R"("speed" must be a number, got the string 'NaN')"},
      {R"({"speed": "fast", "safety": [1], "ok": true})", R"("speed" must be a number, got the string)"},
      {R"({"speed": true, "safety": [1], "ok": true})", R"("speed" must be a number, got a boolean)"},
      {R"({"speed": null, "safety": [1], "ok": true})", R"("speed" must be a number, got null)"},
      {R"({"speed": 0.1, "safety": -1e308, "ok": true})",
       R"("safety" is -1e+308, outside [-1000000000, 1000000000])"},
      {R"({"speed": 0.1, "safety": "low", "ok": true})",
       R"("safety" must be a number, got the string 'low')"},
      {R"({"speed": 0.1, "safety": [1, null], "ok": true})", R"("safety"[1] must be a number, got null)"},
  };
  for (const Case& c : cases) {
    const Observation obs =
        parse_answer(c.line, request(), c.line.find("[1, null]") == std::string::npos ? 1 : 2);
    EXPECT_FALSE(obs.ok) << c.line;
    EXPECT_EQ(obs.message.rfind("answer refused (", 0), 0u) << obs.message;
    EXPECT_NE(obs.message.find(c.problem), std::string::npos) << c.line << " gave: " << obs.message;
    EXPECT_NE(obs.message.find("): " + c.line), std::string::npos)
        << "the raw answer is kept: " << obs.message;
  }
}

// Found by fuzz_bridge: bytes after a NUL end the JSON for the parser but stay in the raw answer,
// and a bridge may send bytes that are not UTF-8; the trial log (JSON) must still hold the message.
TEST(Protocol, ARawAnswerThatIsNotUtf8IsKeptAsValidUtf8) {
  const std::string tail = std::string("\0Infinity{\"x", 12) + "\xff\xfe\xc3";
  const Observation obs =
      parse_answer(std::string(R"({"speed": 1e308, "safety": [1], "ok": true})") + tail, request(), 1);
  ASSERT_FALSE(obs.ok);
  EXPECT_NO_THROW((void)nlohmann::json(obs.message).dump()) << obs.message;
  EXPECT_NE(obs.message.find("\xEF\xBF\xBD"), std::string::npos) << "invalid bytes become U+FFFD";

  const std::string what = error_of("{\"speed\": \xff}");
  EXPECT_NE(what.find("not JSON"), std::string::npos) << what;
  EXPECT_NO_THROW((void)nlohmann::json(what).dump()) << what;
}

TEST(Protocol, BoundsAreInsideAndDigitsBeyondADoubleAreRounded) {
  Observation obs = parse_answer(R"({"speed": 100, "safety": [1e9, -1e9], "ok": true})", request(), 2);
  EXPECT_TRUE(obs.ok) << obs.message;
  obs = parse_answer(R"({"speed": 0.12345678901234567890123456789, "safety": 1, "ok": true})", request(), 1);
  EXPECT_TRUE(obs.ok) << obs.message;
  EXPECT_DOUBLE_EQ(obs.speed, 0.12345678901234568);
  obs = parse_answer(R"({"speed": 1e-999, "safety": 1, "ok": true, "message": "NaN 1e999"})", request(), 1);
  EXPECT_TRUE(obs.ok) << obs.message;
  EXPECT_EQ(obs.speed, 0.0);
  EXPECT_EQ(obs.message, "NaN 1e999");  // text in strings is left alone
}

TEST(Protocol, ALongRefusedAnswerIsKeptCutAtACharacterBoundary) {
  // "é" is two bytes; the cut at 4096 bytes would split one
  std::string line = R"({"speed": NaN, "safety": [1], "ok": true, "message": ")";
  while (line.size() < 4095) line += "x";
  while (line.size() < 5000) line += "\xc3\xa9";
  line += "\"}";
  const Observation obs = parse_answer(line, request(), 1);
  ASSERT_FALSE(obs.ok);
  EXPECT_NE(obs.message.find("... (" + std::to_string(line.size()) + " bytes)"), std::string::npos);
  EXPECT_NO_THROW((void)nlohmann::json(obs.message).dump());  // valid UTF-8: the log can hold it
}

namespace {

RerunRequest rerun(int k = 2) { return RerunRequest{k, 6, true, request(5)}; }

std::string rerun_error_of(const std::string& line) {
  try {
    parse_answer(line, rerun(), 1);
  } catch (const RobotError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Protocol, ARerunIsTheGaitsTrialRequestWithItsNumber) {
  const auto line = nlohmann::json::parse(encode_request(rerun()));
  EXPECT_EQ(line["trial"], 5) << "the gait's trial number, so a bridge that ignores the key runs it again";
  EXPECT_EQ(line["cell"], 42);
  EXPECT_EQ(line["revalidation"], 2);
  nlohmann::json without = line;
  without.erase("revalidation");
  EXPECT_EQ(without, nlohmann::json::parse(encode_request(request(5))));
  RerunRequest noise_free = rerun();
  noise_free.noise = false;
  EXPECT_THROW(encode_request(noise_free), InvalidArgument) << "a bridge has no noise-free run";
  EXPECT_THROW(encode_request(RerunRequest{7, 6, true, request(5)}), InvalidArgument) << "beyond the plan";
}

TEST(Protocol, ARerunAnswerIsATrialAnswerAndItsEchoMustMatch) {
  // A bridge that knows nothing of re-runs answers as for the trial.
  Observation obs = parse_answer(R"({"trial": 5, "speed": 0.2, "safety": [1.1], "ok": true})", rerun(), 1);
  EXPECT_TRUE(obs.ok);
  EXPECT_DOUBLE_EQ(obs.speed, 0.2);
  obs =
      parse_answer(R"({"trial": 5, "revalidation": 2, "speed": 0.3, "safety": 1.2, "ok": true})", rerun(), 1);
  EXPECT_DOUBLE_EQ(obs.safety.at(0), 1.2);
  std::string e =
      rerun_error_of(R"({"trial": 5, "revalidation": 1, "speed": 0.3, "safety": 1.2, "ok": true})");
  EXPECT_EQ(e.rfind("re-run 2 (trial 5's gait): answer is for re-run 1, expected 2 (bridge out of step)", 0),
            0u)
      << e;
  e = rerun_error_of(R"({"trial": 4, "speed": 0.3, "safety": 1.2, "ok": true})");
  EXPECT_EQ(e.rfind("re-run 2 (trial 5's gait): answer is for trial 4, expected 5", 0), 0u) << e;
  e = rerun_error_of("not json");
  EXPECT_EQ(e.rfind("re-run 2 (trial 5's gait): answer is not JSON", 0), 0u) << e;
  obs = parse_answer(R"({"ok": false, "message": "operator abort"})", rerun(), 1);
  EXPECT_FALSE(obs.ok);
  EXPECT_EQ(obs.message, "operator abort");
}
