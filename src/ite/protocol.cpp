#include "safeite/ite/protocol.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "safeite/core/error.hpp"

namespace safeite::ite {

namespace {

using nlohmann::json;

// A short, printable excerpt of a bad line for error messages.
std::string excerpt(const std::string& line) {
  constexpr std::size_t kMax = 80;
  std::string out;
  for (char c : line.substr(0, kMax)) out += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? '?' : c;
  if (line.size() > kMax) out += "...";
  return "'" + out + "'";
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

double finite_number(const json& value, const std::string& what, const TrialRequest& request) {
  if (!value.is_number()) fail(request, what + " must be a number, got " + type_name(value));
  const double x = value.get<double>();
  if (!std::isfinite(x)) fail(request, what + " is not finite");
  return x;
}

json parse_object(const std::string& line, const TrialRequest& request) {
  json answer;
  try {
    answer = json::parse(line);
  } catch (const json::parse_error& e) {
    std::string hint;
    if (line.find("NaN") != std::string::npos || line.find("Infinity") != std::string::npos) {
      hint = " (NaN and Infinity are not JSON; a bridge must send finite numbers)";
    } else if (line.empty() || line.front() != '{') {
      hint = " (a bridge must write only protocol lines on stdout; send its logs to stderr)";
    }
    fail(request, "answer is not JSON" + hint + ": " + excerpt(line));
  } catch (const json::exception&) {
    fail(request, "answer has a number out of range (not a finite double): " + excerpt(line));
  }
  if (!answer.is_object())
    fail(request, std::string("answer must be a JSON object, got ") + type_name(answer));
  return answer;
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

Observation parse_answer(const std::string& line, const TrialRequest& request, std::size_t safety_count) {
  if (safety_count < 1) fail(request, "safety_count must be >= 1");
  const json answer = parse_object(line, request);
  if (answer.contains("hello")) fail(request, "unexpected hello line in place of an answer");

  if (answer.contains("trial")) {
    const json& t = answer["trial"];
    if (!t.is_number_integer() || t.get<long long>() != request.trial) {
      fail(request, "answer is for trial " + t.dump() + ", expected " + std::to_string(request.trial) +
                        " (bridge out of step)");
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
  obs.speed = finite_number(answer["speed"], "\"speed\"", request);

  if (!answer.contains("safety")) fail(request, "answer has no \"safety\" key: " + excerpt(line));
  const json& safety = answer["safety"];
  if (safety.is_number()) {
    obs.safety.push_back(finite_number(safety, "\"safety\"", request));
  } else if (safety.is_array()) {
    for (std::size_t i = 0; i < safety.size(); ++i) {
      obs.safety.push_back(finite_number(safety[i], "\"safety\"[" + std::to_string(i) + "]", request));
    }
  } else {
    fail(request,
         std::string("\"safety\" must be a list of numbers (or one number), got ") + type_name(safety));
  }
  if (obs.safety.size() != safety_count) {
    fail(request, "\"safety\" has " + std::to_string(obs.safety.size()) + " values, expected " +
                      std::to_string(safety_count));
  }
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
