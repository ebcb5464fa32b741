#include "safeite/ite/trial_record.hpp"

#include <cmath>
#include <cstdint>
#include <ctime>
#include <sstream>

#include "safeite/core/error.hpp"
#include "safeite/core/io.hpp"
#include "safeite/core/version.hpp"

namespace safeite::ite {

using nlohmann::json;

namespace {

void check_finite(double x, const std::string& field) {
  if (!std::isfinite(x)) throw InvalidArgument("trial record: " + field + " is not finite");
}

void check_finite(const std::vector<double>& xs, const std::string& field) {
  for (std::size_t i = 0; i < xs.size(); ++i) check_finite(xs[i], field + "[" + std::to_string(i) + "]");
}

// Typed access to one key of a log line, with messages naming the key.
const json& require(const json& line, const char* key) {
  if (!line.contains(key)) throw InvalidArgument(std::string("missing key \"") + key + "\"");
  return line[key];
}

double number(const json& value, const std::string& key) {
  if (!value.is_number()) throw InvalidArgument("\"" + key + "\" must be a number, got " + value.dump());
  const double x = value.get<double>();
  if (!std::isfinite(x)) throw InvalidArgument("\"" + key + "\" is not finite");
  return x;
}

std::int64_t integer(const json& value, const std::string& key) {
  if (!value.is_number_integer())
    throw InvalidArgument("\"" + key + "\" must be an integer, got " + value.dump());
  if (value.is_number_unsigned() && value.get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX)) {
    throw InvalidArgument("\"" + key + "\" is out of range: " + value.dump());
  }
  return value.get<std::int64_t>();
}

std::string text(const json& value, const std::string& key) {
  if (!value.is_string()) throw InvalidArgument("\"" + key + "\" must be a string, got " + value.dump());
  return value.get<std::string>();
}

bool boolean(const json& value, const std::string& key) {
  if (!value.is_boolean())
    throw InvalidArgument("\"" + key + "\" must be true or false, got " + value.dump());
  return value.get<bool>();
}

// Numbers anywhere inside an algorithm's entries must be finite: JSON has no NaN, and nlohmann would
// write one as null, which reads back as something else.
void check_finite_json(const json& value, const std::string& key) {
  if (value.is_number_float() && !std::isfinite(value.get<double>())) {
    throw InvalidArgument("trial record: " + key + " is not finite");
  }
  if (value.is_object()) {
    for (auto it = value.begin(); it != value.end(); ++it)
      check_finite_json(it.value(), key + "." + it.key());
  } else if (value.is_array()) {
    for (std::size_t i = 0; i < value.size(); ++i)
      check_finite_json(value[i], key + "[" + std::to_string(i) + "]");
  }
}

// The keys of a trial line that the record itself owns; any other key is an algorithm's field.
bool is_record_key(const std::string& key) {
  static const char* const kKeys[] = {"type",        "trial",       "cell",      "params", "descriptor",
                                      "predictions", "acquisition", "ok",        "speed",  "safety",
                                      "safe",        "message",     "wall_time", "extra"};
  for (const char* k : kKeys) {
    if (key == k) return true;
  }
  return false;
}

std::vector<double> numbers(const json& value, const std::string& key) {
  if (!value.is_array())
    throw InvalidArgument("\"" + key + "\" must be a list of numbers, got " + value.dump());
  std::vector<double> out;
  for (std::size_t i = 0; i < value.size(); ++i)
    out.push_back(number(value[i], key + "[" + std::to_string(i) + "]"));
  return out;
}

void expect_type(const json& line, const char* type) {
  if (!line.is_object()) throw InvalidArgument("a log line must be a JSON object");
  const std::string got = text(require(line, "type"), "type");
  if (got != type)
    throw InvalidArgument(std::string("expected a \"") + type + "\" line, got \"" + got + "\"");
}

// Keys whose values differ between two JSON objects, as dotted paths.
void differing_keys(const json& a, const json& b, const std::string& prefix, std::vector<std::string>* out) {
  if (a.is_object() && b.is_object()) {
    for (auto it = a.begin(); it != a.end(); ++it) {
      const std::string path = prefix.empty() ? it.key() : prefix + "." + it.key();
      if (!b.contains(it.key())) {
        out->push_back(path + " (only in the log)");
      } else {
        differing_keys(it.value(), b[it.key()], path, out);
      }
    }
    for (auto it = b.begin(); it != b.end(); ++it) {
      if (!a.contains(it.key()))
        out->push_back((prefix.empty() ? it.key() : prefix + "." + it.key()) + " (new)");
    }
  } else if (a != b) {
    out->push_back(prefix.empty() ? "(whole config)" : prefix);
  }
}

std::string first_differing_line(const std::string& a, const std::string& b) {
  std::istringstream sa(a);
  std::istringstream sb(b);
  std::string la;
  std::string lb;
  for (int n = 1;; ++n) {
    const bool ga = static_cast<bool>(std::getline(sa, la));
    const bool gb = static_cast<bool>(std::getline(sb, lb));
    if (!ga && !gb) return "";
    if (!ga || !gb || la != lb) {
      return "line " + std::to_string(n) + ": log has '" + (ga ? la : "<end>") + "', this run has '" +
             (gb ? lb : "<end>") + "'";
    }
  }
}

}  // namespace

std::string utc_timestamp() { return io::utc_timestamp(); }

void RevalidationPlan::validate() const {
  check_range("revalidation.noisy", noisy, count_range());
  check_range("revalidation.noise_free", noise_free, count_range());
}

std::string RevalidationPlan::text() const {
  if (total() == 0) return "none";
  std::string out;
  if (noisy > 0) out = std::to_string(noisy) + " noisy";
  if (noise_free > 0) out += (out.empty() ? "" : " and ") + std::to_string(noise_free) + " noise-free";
  return out + (total() == 1 ? " re-run" : " re-runs");
}

json to_json(const RevalidationPlan& plan) {
  plan.validate();
  return {{"noisy", plan.noisy}, {"noise_free", plan.noise_free}};
}

RevalidationPlan revalidation_plan_from_json(const json& value) {
  if (!value.is_object())
    throw InvalidArgument("\"revalidation\" must be an object {noisy, noise_free}, got " + value.dump());
  RevalidationPlan plan;
  for (const char* key : {"noisy", "noise_free"}) {
    const std::int64_t n = integer(require(value, key), std::string("revalidation.") + key);
    if (!RevalidationPlan::count_range().contains(static_cast<double>(n))) {
      throw InvalidArgument(std::string("\"revalidation.") + key + "\" must be in 0..100, got " +
                            std::to_string(n));
    }
    (std::string(key) == "noisy" ? plan.noisy : plan.noise_free) = static_cast<int>(n);
  }
  return plan;
}

RerunRecord make_rerun_record(const RerunRequest& request, const Observation& observation,
                              const std::vector<double>& thresholds) {
  validate_request(request);
  const std::string where = "re-run " + std::to_string(request.rerun) + ": observation: ";
  RerunRecord r;
  r.rerun = request.rerun;
  r.noise = request.noise;
  r.trial = request.gait.trial;
  r.cell = request.gait.cell;
  r.ok = observation.ok;
  r.message = observation.message;
  r.wall_time = observation.wall_time;
  if (!std::isfinite(r.wall_time) || r.wall_time < 0) throw InvalidArgument(where + "wall_time is not >= 0");
  if (!observation.ok) return r;
  if (!std::isfinite(observation.speed)) throw InvalidArgument(where + "speed is not finite");
  if (observation.safety.size() != thresholds.size()) {
    throw InvalidArgument(where + std::to_string(observation.safety.size()) + " safety values, expected " +
                          std::to_string(thresholds.size()));
  }
  r.speed = observation.speed;
  r.safety = observation.safety;
  r.safe = is_safe(observation.safety, thresholds);  // refuses a value that is not finite
  return r;
}

TrialRecord make_trial_record(const TrialRequest& request, const Observation& observation,
                              const std::vector<double>& thresholds) {
  TrialRecord r;
  r.trial = request.trial;
  r.cell = request.cell;
  r.params = request.params;
  r.descriptor = request.descriptor;
  r.ok = observation.ok;
  r.message = observation.message;
  r.wall_time = observation.wall_time;
  if (observation.ok) {
    r.speed = observation.speed;
    r.safety = observation.safety;
    r.safe = is_safe(observation.safety, thresholds);
  }
  return r;
}

LogHeader make_header(std::string map_hash, std::string algorithm, json config, std::uint64_t seed) {
  LogHeader h;
  h.map_hash = std::move(map_hash);
  h.algorithm = std::move(algorithm);
  h.config = std::move(config);
  h.seed = seed;
  h.start_time = utc_timestamp();
  h.software_version = kVersion;
  return h;
}

json to_json(const LogHeader& header) {
  if (header.algorithm.empty()) throw InvalidArgument("log header: algorithm is empty");
  if (header.map_hash.empty()) throw InvalidArgument("log header: map_hash is empty");
  if (!header.config.is_object() && !header.config.is_string()) {
    throw InvalidArgument("log header: config must be a JSON object or a string of YAML text");
  }
  if (!header.extra.is_object()) throw InvalidArgument("log header: extra must be a JSON object");
  json line{{"type", "header"},
            {"format", kTrialLogFormat},
            {"version", kTrialLogVersion},
            {"map_hash", header.map_hash},
            {"algorithm", header.algorithm},
            {"config", header.config},
            {"seed", header.seed},
            {"start_time", header.start_time},
            {"software_version", header.software_version},
            {"robot", header.robot},
            {"extra", header.extra}};
  if (header.revalidation) line["revalidation"] = to_json(*header.revalidation);
  return line;
}

LogHeader header_from_json(const json& line) {
  expect_type(line, "header");
  const std::string format = text(require(line, "format"), "format");
  if (format != kTrialLogFormat) {
    throw InvalidArgument("not a trial log: format is \"" + format + "\", expected \"" + kTrialLogFormat +
                          "\"");
  }
  const std::int64_t version = integer(require(line, "version"), "version");
  if (version != kTrialLogVersion) {
    throw InvalidArgument("trial log version " + std::to_string(version) +
                          " is not supported (this build reads " + std::to_string(kTrialLogVersion) + ")");
  }
  LogHeader h;
  h.map_hash = text(require(line, "map_hash"), "map_hash");
  h.algorithm = text(require(line, "algorithm"), "algorithm");
  h.config = require(line, "config");
  if (!h.config.is_object() && !h.config.is_string()) {
    throw InvalidArgument("\"config\" must be an object or a string of YAML text");
  }
  const json& seed = require(line, "seed");
  if (!seed.is_number_unsigned() && !(seed.is_number_integer() && seed.get<std::int64_t>() >= 0)) {
    throw InvalidArgument("\"seed\" must be a non-negative integer, got " + seed.dump());
  }
  h.seed = seed.get<std::uint64_t>();
  h.start_time = text(require(line, "start_time"), "start_time");
  h.software_version = text(require(line, "software_version"), "software_version");
  if (line.contains("robot")) h.robot = text(line["robot"], "robot");
  if (line.contains("extra")) {
    if (!line["extra"].is_object()) throw InvalidArgument("\"extra\" must be an object");
    h.extra = line["extra"];
  }
  if (line.contains("revalidation")) h.revalidation = revalidation_plan_from_json(line["revalidation"]);
  return h;
}

json to_json(const TrialRecord& r) {
  if (r.trial < 1) throw InvalidArgument("trial record: trial must be >= 1, got " + std::to_string(r.trial));
  if (r.cell < 0) throw InvalidArgument("trial record " + std::to_string(r.trial) + ": cell must be >= 0");
  check_finite(r.params, "params");
  check_finite(r.descriptor, "descriptor");
  json predictions = json::object();
  for (const auto& [model, p] : r.predictions) {
    check_finite(p.mean, "predictions." + model + ".mean");
    check_finite(p.sigma, "predictions." + model + ".sigma");
    if (p.sigma < 0.0) throw InvalidArgument("trial record: predictions." + model + ".sigma is negative");
    predictions[model] = {{"mean", p.mean}, {"sigma", p.sigma}};
  }
  check_finite(r.acquisition, "acquisition");
  check_finite(r.wall_time, "wall_time");
  if (r.wall_time < 0.0) throw InvalidArgument("trial record: wall_time is negative");
  if (!r.extra.is_object()) throw InvalidArgument("trial record: extra must be a JSON object");
  check_finite_json(r.extra, "extra");
  if (!r.fields.is_object()) throw InvalidArgument("trial record: fields must be a JSON object");
  json line = {{"type", "trial"},
               {"trial", r.trial},
               {"cell", r.cell},
               {"params", r.params},
               {"descriptor", r.descriptor},
               {"predictions", predictions},
               {"acquisition", r.acquisition},
               {"ok", r.ok}};
  if (r.ok) {
    check_finite(r.speed, "speed");
    if (r.safety.empty())
      throw InvalidArgument("trial record " + std::to_string(r.trial) + ": safety is empty");
    check_finite(r.safety, "safety");
    line["speed"] = r.speed;
    line["safety"] = r.safety;
    line["safe"] = r.safe;
  } else {
    if (r.safe)
      throw InvalidArgument("trial record " + std::to_string(r.trial) +
                            ": a trial that did not run "
                            "(ok = false) cannot be safe");
    line["safe"] = false;
  }
  line["message"] = r.message;
  line["wall_time"] = r.wall_time;
  if (!r.extra.empty()) line["extra"] = r.extra;
  for (auto it = r.fields.begin(); it != r.fields.end(); ++it) {
    if (is_record_key(it.key())) {
      throw InvalidArgument("trial record: field '" + it.key() + "' is one of the record's own keys");
    }
    check_finite_json(it.value(), it.key());
    line[it.key()] = it.value();
  }
  return line;
}

TrialRecord trial_from_json(const json& line) {
  expect_type(line, "trial");
  TrialRecord r;
  const std::int64_t trial = integer(require(line, "trial"), "trial");
  if (trial < 1 || trial > 1'000'000'000) throw InvalidArgument("\"trial\" must be >= 1");
  r.trial = static_cast<int>(trial);
  r.cell = integer(require(line, "cell"), "cell");
  if (r.cell < 0) throw InvalidArgument("\"cell\" must be >= 0");
  r.params = numbers(require(line, "params"), "params");
  r.descriptor = numbers(require(line, "descriptor"), "descriptor");
  const json& predictions = require(line, "predictions");
  if (!predictions.is_object()) throw InvalidArgument("\"predictions\" must be an object by model name");
  for (auto it = predictions.begin(); it != predictions.end(); ++it) {
    const std::string key = "predictions." + it.key();
    if (!it.value().is_object()) throw InvalidArgument("\"" + key + "\" must be an object {mean, sigma}");
    ModelPrediction p;
    p.mean = number(require(it.value(), "mean"), key + ".mean");
    p.sigma = number(require(it.value(), "sigma"), key + ".sigma");
    if (p.sigma < 0.0) throw InvalidArgument("\"" + key + ".sigma\" is negative");
    r.predictions[it.key()] = p;
  }
  r.acquisition = number(require(line, "acquisition"), "acquisition");
  r.ok = boolean(require(line, "ok"), "ok");
  r.safe = boolean(require(line, "safe"), "safe");
  if (r.ok) {
    r.speed = number(require(line, "speed"), "speed");
    r.safety = numbers(require(line, "safety"), "safety");
    if (r.safety.empty()) throw InvalidArgument("\"safety\" is empty");
  } else if (r.safe) {
    throw InvalidArgument("a trial with \"ok\": false cannot be \"safe\"");
  }
  if (line.contains("message")) r.message = text(line["message"], "message");
  r.wall_time = number(require(line, "wall_time"), "wall_time");
  if (r.wall_time < 0.0) throw InvalidArgument("\"wall_time\" is negative");
  if (line.contains("extra")) {
    if (!line["extra"].is_object()) throw InvalidArgument("\"extra\" must be an object");
    r.extra = line["extra"];
  }
  for (auto it = line.begin(); it != line.end(); ++it) {
    if (!is_record_key(it.key())) r.fields[it.key()] = it.value();
  }
  return r;
}

json to_json(const RerunRecord& r) {
  const std::string where = "re-run record " + std::to_string(r.rerun) + ": ";
  if (r.rerun < 1) throw InvalidArgument("re-run record: rerun must be >= 1, got " + std::to_string(r.rerun));
  if (r.trial < 1) throw InvalidArgument(where + "trial must be >= 1");
  if (r.cell < 0) throw InvalidArgument(where + "cell must be >= 0");
  check_finite(r.wall_time, "wall_time");
  if (r.wall_time < 0.0) throw InvalidArgument(where + "wall_time is negative");
  json line = {{"type", "revalidation"}, {"rerun", r.rerun}, {"noise", r.noise},
               {"trial", r.trial},       {"cell", r.cell},   {"ok", r.ok}};
  if (r.ok) {
    check_finite(r.speed, "speed");
    if (r.safety.empty()) throw InvalidArgument(where + "safety is empty");
    check_finite(r.safety, "safety");
    line["speed"] = r.speed;
    line["safety"] = r.safety;
  } else if (r.safe) {
    throw InvalidArgument(where + "a re-run that did not run (ok = false) cannot be safe");
  }
  line["safe"] = r.ok && r.safe;
  line["message"] = r.message;
  line["wall_time"] = r.wall_time;
  return line;
}

RerunRecord rerun_from_json(const json& line) {
  expect_type(line, "revalidation");
  RerunRecord r;
  const std::int64_t rerun = integer(require(line, "rerun"), "rerun");
  if (rerun < 1 || rerun > 1'000'000) throw InvalidArgument("\"rerun\" must be >= 1");
  r.rerun = static_cast<int>(rerun);
  r.noise = boolean(require(line, "noise"), "noise");
  const std::int64_t trial = integer(require(line, "trial"), "trial");
  if (trial < 1 || trial > 1'000'000'000) throw InvalidArgument("\"trial\" must be >= 1");
  r.trial = static_cast<int>(trial);
  r.cell = integer(require(line, "cell"), "cell");
  if (r.cell < 0) throw InvalidArgument("\"cell\" must be >= 0");
  r.ok = boolean(require(line, "ok"), "ok");
  r.safe = boolean(require(line, "safe"), "safe");
  if (r.ok) {
    r.speed = number(require(line, "speed"), "speed");
    r.safety = numbers(require(line, "safety"), "safety");
    if (r.safety.empty()) throw InvalidArgument("\"safety\" is empty");
  } else if (r.safe) {
    throw InvalidArgument("a re-run with \"ok\": false cannot be \"safe\"");
  }
  if (line.contains("message")) r.message = text(line["message"], "message");
  r.wall_time = number(require(line, "wall_time"), "wall_time");
  if (r.wall_time < 0.0) throw InvalidArgument("\"wall_time\" is negative");
  return r;
}

std::string header_mismatch(const LogHeader& recorded, const LogHeader& expected) {
  std::vector<std::string> problems;
  if (recorded.map_hash != expected.map_hash) {
    problems.push_back("map hash " + recorded.map_hash + " in the log, " + expected.map_hash +
                       " for this run");
  }
  if (recorded.algorithm != expected.algorithm) {
    problems.push_back("algorithm '" + recorded.algorithm + "' in the log, '" + expected.algorithm +
                       "' for this run");
  }
  if (recorded.seed != expected.seed) {
    problems.push_back("seed " + std::to_string(recorded.seed) + " in the log, " +
                       std::to_string(expected.seed) + " for this run");
  }
  if (recorded.config != expected.config) {
    std::string what;
    if (recorded.config.is_string() && expected.config.is_string()) {
      what = first_differing_line(recorded.config.get<std::string>(), expected.config.get<std::string>());
    } else {
      std::vector<std::string> keys;
      differing_keys(recorded.config, expected.config, "", &keys);
      for (std::size_t i = 0; i < keys.size(); ++i) what += (i ? ", " : "") + keys[i];
    }
    problems.push_back("config differs (" + what + ")");
  }
  if (recorded.revalidation && expected.revalidation && *recorded.revalidation != *expected.revalidation) {
    problems.push_back("re-validation " + recorded.revalidation->text() + " in the log, " +
                       expected.revalidation->text() + " for this run");
  }
  std::string out;
  for (std::size_t i = 0; i < problems.size(); ++i) out += (i ? "; " : "") + problems[i];
  return out;
}

}  // namespace safeite::ite
