#include "safeite/ite/protocol.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "safeite/core/error.hpp"
#include "safeite/core/range.hpp"

namespace safeite::ite {

namespace {

using nlohmann::json;

// `text` as valid UTF-8, each invalid byte as U+FFFD: a bridge may send any bytes, and what it sent
// ends up in error messages and in the trial log, which is JSON and needs UTF-8. nlohmann's own
// replacement, so that what comes out is exactly what its dump() accepts.
std::string valid_utf8(const std::string& text) {
  return json::parse(json(text).dump(-1, ' ', false, json::error_handler_t::replace)).get<std::string>();
}

// A short, printable excerpt of a bad line for error messages.
std::string excerpt(const std::string& line) {
  constexpr std::size_t kMax = 80;
  std::string out;
  for (char c : line.substr(0, kMax)) out += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? '?' : c;
  if (line.size() > kMax) out += "...";
  return "'" + valid_utf8(out) + "'";
}

const char* type_name(const json& value) {
  switch (value.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return "a boolean";
    case json::value_t::string:
      return "a string";
    case json::value_t::array:
      return "a list";
    case json::value_t::object:
      return "an object";
    case json::value_t::discarded:
      return "invalid";
    default:
      return "a number";
  }
}

[[noreturn]] void fail(const TrialRequest& request, const std::string& problem) {
  throw RobotError("trial " + std::to_string(request.trial) + ": " + problem);
}

// A value that JSON cannot carry (NaN, Infinity, a number beyond a double) stands in the parsed
// answer as a string holding this marker and the token as sent, so that the answer's structure
// can still be read and the one value blamed.
constexpr char kUnreadable = '\x01';  // written as \u0001 below

// `line` with NaN, Infinity, -Infinity and numbers beyond a double (outside strings) replaced by
// marked strings.
std::string mark_unreadable_numbers(const std::string& line) {
  std::string out;
  out.reserve(line.size());
  bool in_string = false;
  for (std::size_t i = 0; i < line.size();) {
    const char c = line[i];
    if (in_string) {
      out += c;
      if (c == '\\' && i + 1 < line.size()) out += line[++i];
      if (c == '"') in_string = false;
      ++i;
      continue;
    }
    if (c == '"') in_string = true;
    const bool starts_token = c == '-' || (c >= '0' && c <= '9') || c == 'N' || c == 'I';
    if (!starts_token) {
      out += c;
      ++i;
      continue;
    }
    std::size_t end = i + 1;
    while (end < line.size() && (std::isalnum(static_cast<unsigned char>(line[end])) || line[end] == '.' ||
                                 line[end] == '+' || line[end] == '-')) {
      ++end;
    }
    const std::string token = line.substr(i, end - i);
    const bool word = token == "NaN" || token == "Infinity" || token == "-Infinity";
    const bool huge = !word && std::isdigit(static_cast<unsigned char>(token.back())) &&
                      std::fabs(std::strtod(token.c_str(), nullptr)) == HUGE_VAL;
    if (word || huge) {
      out += "\"\\u0001" + token + "\"";  // kUnreadable, escaped
    } else {
      out += token;
    }
    i = end;
  }
  return out;
}

json parse_object(const std::string& line, const TrialRequest& request) {
  json answer;
  try {
    answer = json::parse(mark_unreadable_numbers(line));
  } catch (const json::exception&) {
    std::string hint;
    if (line.empty() || line.front() != '{') {
      hint = " (a bridge must write only protocol lines on stdout; send its logs to stderr)";
    }
    fail(request, "answer is not JSON" + hint + ": " + excerpt(line));
  }
  if (!answer.is_object())
    fail(request, std::string("answer must be a JSON object, got ") + type_name(answer));
  return answer;
}

// What is wrong with one measured value ("" when it is a number in `range`): not a number, not
// finite, beyond a double, or outside its physical bounds.
std::string value_problem(const json& value, const std::string& what, const Range& range,
                          const std::string& unit) {
  if (value.is_string()) {
    const std::string& s = value.get_ref<const std::string&>();
    if (!s.empty() && s[0] == kUnreadable) {
      const std::string token = s.substr(1);
      const bool word = token == "NaN" || token == "Infinity" || token == "-Infinity";
      return what + " is " + excerpt(token) +
             (word ? ", not a finite number (JSON has no NaN or Infinity)"
                   : ", beyond the range of a double");
    }
    return what + " must be a number, got the string " + excerpt(s);
  }
  if (!value.is_number()) return what + " must be a number, got " + type_name(value);
  const double x = value.get<double>();
  if (!range.contains(x)) return what + " is " + number_text(x) + ", outside " + range.text() + unit;
  return "";
}

// The answer as a failed trial: the problem and the raw answer (at most kMaxKept bytes, cut at a
// character boundary, control characters as '?', invalid UTF-8 as U+FFFD) in its message.
Observation refused(const std::string& line, const std::string& problem) {
  constexpr std::size_t kMaxKept = 4096;
  std::size_t n = std::min(line.size(), kMaxKept);
  while (n < line.size() && n > 0 && (static_cast<unsigned char>(line[n]) & 0xC0) == 0x80) --n;
  std::string kept = line.substr(0, n);
  for (char& c : kept) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  }
  kept = valid_utf8(kept);
  if (n < line.size()) kept += "... (" + std::to_string(line.size()) + " bytes)";
  Observation obs;
  obs.ok = false;
  obs.message = "answer refused (" + problem + "): " + kept;
  return obs;
}

}  // namespace

std::string encode_request(const TrialRequest& request) {
  validate_request(request);
  json line = {{"trial", request.trial},
               {"cell", request.cell},
               {"params", request.params},
               {"descriptor", request.descriptor}};
  return line.dump();
}

std::string encode_request(const RerunRequest& request) {
  validate_request(request);
  if (!request.noise) {
    throw InvalidArgument("re-run " + std::to_string(request.rerun) +
                          ": a bridge runs every gait with the robot's own noise (no noise-free re-run)");
  }
  json line = json::parse(encode_request(request.gait));
  line["revalidation"] = request.rerun;
  return line.dump();
}

Observation parse_answer(const std::string& line, const RerunRequest& request, std::size_t safety_count) {
  const std::string label = "re-run " + std::to_string(request.rerun) + " (trial " +
                            std::to_string(request.gait.trial) + "'s gait): ";
  const std::string prefix = "trial " + std::to_string(request.gait.trial) + ": ";
  try {
    const json answer = json::parse(mark_unreadable_numbers(line), nullptr, false);
    if (answer.is_object() && answer.contains("revalidation")) {
      const json& k = answer["revalidation"];
      if (!k.is_number_integer() || k.get<long long>() != request.rerun) {
        throw RobotError(prefix + "answer is for re-run " + k.dump() + ", expected " +
                         std::to_string(request.rerun) + " (bridge out of step): " + excerpt(line));
      }
    }
    return parse_answer(line, request.gait, safety_count);
  } catch (const RobotError& e) {
    // parse_answer names the gait's trial; say that this was a re-run of it.
    std::string what = e.what();
    if (what.rfind(prefix, 0) == 0) what = what.substr(prefix.size());
    throw RobotError(label + what);
  }
}

Observation parse_answer(const std::string& line, const TrialRequest& request, std::size_t safety_count) {
  if (safety_count < 1) fail(request, "safety_count must be >= 1");
  const json answer = parse_object(line, request);
  if (answer.contains("hello")) fail(request, "unexpected hello line in place of an answer");

  if (answer.contains("trial")) {
    const json& t = answer["trial"];
    if (!t.is_number_integer() || t.get<long long>() != request.trial) {
      fail(request, "answer is for trial " + t.dump() + ", expected " + std::to_string(request.trial) +
                        " (bridge out of step): " + excerpt(line));
    }
  }

  Observation obs;
  if (!answer.contains("ok")) fail(request, "answer has no \"ok\" key: " + excerpt(line));
  if (!answer["ok"].is_boolean()) {
    fail(request, std::string("\"ok\" must be true or false, got ") + type_name(answer["ok"]));
  }
  obs.ok = answer["ok"].get<bool>();
  if (answer.contains("message")) {
    if (!answer["message"].is_string()) {
      fail(request, std::string("\"message\" must be a string, got ") + type_name(answer["message"]));
    }
    obs.message = answer["message"].get<std::string>();
  }
  if (!obs.ok) {
    if (obs.message.empty()) obs.message = "the robot reported it could not run the trial (ok: false)";
    return obs;
  }

  if (!answer.contains("speed")) fail(request, "answer has no \"speed\" key: " + excerpt(line));
  if (!answer.contains("safety")) fail(request, "answer has no \"safety\" key: " + excerpt(line));
  const json& safety = answer["safety"];
  const json values = safety.is_array() ? safety : json::array({safety});
  if (values.size() != safety_count) {
    fail(request, "\"safety\" has " + std::to_string(values.size()) + " values, expected " +
                      std::to_string(safety_count));
  }
  // The structure is sound: from here a bad value fails this trial, not the session.
  std::string problem = value_problem(answer["speed"], "\"speed\"", speed_range(), " m/s");
  for (std::size_t i = 0; problem.empty() && i < values.size(); ++i) {
    const std::string what = safety.is_array() ? "\"safety\"[" + std::to_string(i) + "]" : "\"safety\"";
    problem = value_problem(values[i], what, safety_range(), "");
  }
  if (!problem.empty()) return refused(line, problem);
  obs.speed = answer["speed"].get<double>();
  for (const json& v : values) obs.safety.push_back(v.get<double>());
  return obs;
}

std::optional<BridgeHello> parse_hello(const std::string& line) {
  json value;
  try {
    value = json::parse(line);
  } catch (const json::exception&) {
    return std::nullopt;
  }
  if (!value.is_object() || !value.contains("hello")) return std::nullopt;
  BridgeHello hello;
  if (!value.contains("protocol") || !value["protocol"].is_number_integer()) {
    throw RobotError("hello line has no integer \"protocol\" version: " + excerpt(line));
  }
  hello.protocol = value["protocol"].get<int>();
  if (hello.protocol != kBridgeProtocol) {
    throw RobotError("bridge speaks protocol " + std::to_string(hello.protocol) +
                     " but safe-ite speaks protocol " + std::to_string(kBridgeProtocol));
  }
  if (value.contains("robot")) {
    if (!value["robot"].is_string()) throw RobotError("hello line: \"robot\" must be a string");
    hello.robot = value["robot"].get<std::string>();
  }
  return hello;
}

}  // namespace safeite::ite
