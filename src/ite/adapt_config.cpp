#include "safeite/ite/adapt_config.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "safeite/core/error.hpp"
#include "safeite/core/io.hpp"
#include "safeite/ite/algorithm_registry.hpp"
#include "safeite/ite/robot.hpp"
#include "settings_table.hpp"

namespace safeite::ite {

using config::Field;
using nlohmann::json;

namespace {

template <auto Member>
json get_member(const AdaptConfig& c) {
  return c.*Member;
}
template <auto Member>
void set_member(AdaptConfig& c, const json& v) {
  c.*Member = v.get<std::decay_t<decltype(c.*Member)>>();
}
template <auto Member>
json get_stopping(const AdaptConfig& c) {
  return c.stopping.*Member;
}
template <auto Member>
void set_stopping(AdaptConfig& c, const json& v) {
  c.stopping.*Member = v.get<std::decay_t<decltype(c.stopping.*Member)>>();
}

json get_max_over(const AdaptConfig& c) { return to_string(c.stopping.max_over); }
void set_max_over(AdaptConfig& c, const json& v) {
  c.stopping.max_over = parse_max_over(v.get<std::string>());
}
// The ratio rule's maximum changes nothing with the rule off or for IT&E, so the headers of those runs,
// and of runs logged before the choice existed, stay as they were.
bool max_over_matters(const AdaptConfig& c) {
  return c.stopping.ratio_rule && find_algorithm(c.algorithm).safety_aware;
}
bool is_on(const AdaptConfig& c) { return c.signal_variance_from_map; }  // absent when off: older headers

}  // namespace

const std::vector<ModelSetting>& model_settings() {
  using K = ModelSetting::InLog;
  static const std::vector<ModelSetting> table = {
      {Field::choice("kernel", "squared_exponential", {"squared_exponential", "matern52"},
                     "GP kernel of every model"),
       get_member<&AdaptConfig::kernel>, set_member<&AdaptConfig::kernel>},
      {Field::number("length_scale", 0.1, Range::closed(1e-4, 1e3),
                     "kernel length-scale in the [0,1]-scaled descriptor space"),
       get_member<&AdaptConfig::length_scale>, set_member<&AdaptConfig::length_scale>},
      {Field::number("signal_variance", 1.0, Range::closed(1e-8, 1e8),
                     "kernel signal variance, normalised GP units"),
       get_member<&AdaptConfig::signal_variance>, set_member<&AdaptConfig::signal_variance>},
      {Field::number("noise", 0.01, Range::closed(0, 1e6), "observation noise variance, normalised GP units"),
       get_member<&AdaptConfig::noise>, set_member<&AdaptConfig::noise>},
      {Field::number("offset_variance", 0.0, Range::closed(0, 1e6),
                     "variance of a constant offset shared by the whole map, per model"),
       get_member<&AdaptConfig::offset_variance>, set_member<&AdaptConfig::offset_variance>, K::kDefault},
      {Field::flag("signal_variance_from_map", false,
                   "each GP's signal variance = the variance of the map's values in its units"),
       get_member<&AdaptConfig::signal_variance_from_map>, set_member<&AdaptConfig::signal_variance_from_map>,
       K::kDefault, nullptr, is_on},
      {Field::number("speed_scale", 0.0, Range::closed(0, kMaxAbsSpeed),
                     "speed GP units: speed / speed_scale (0: the map's best speed)"),
       get_member<&AdaptConfig::speed_scale>, set_member<&AdaptConfig::speed_scale>},
      {Field::numbers("constraint_scale", {0.25}, Range::closed(1e-6, 1e6), 1,
                      "safety margin per constraint-GP unit (one value, or one per safety measure)"),
       get_member<&AdaptConfig::constraint_scale>, set_member<&AdaptConfig::constraint_scale>},
      {Field::numbers("thresholds", {}, safety_range(), 0,
                      "safety thresholds (empty: the map's calibrated thresholds)"),
       get_member<&AdaptConfig::thresholds>, set_member<&AdaptConfig::thresholds>},
      {Field::flag("allow_repeats", false, "propose cells already tried"),
       get_member<&AdaptConfig::allow_repeats>, set_member<&AdaptConfig::allow_repeats>},
      {Field::count("stopping.max_trials", 30, limits::trials(), "trial budget"),
       get_stopping<&StoppingConfig::max_trials>, set_stopping<&StoppingConfig::max_trials>},
      {Field::flag("stopping.ratio_rule", false,
                   "also stop once the best (safe) speed >= alpha x the maximum predicted (IT&E's rule)"),
       get_stopping<&StoppingConfig::ratio_rule>, set_stopping<&StoppingConfig::ratio_rule>},
      {Field::number("stopping.alpha", 0.9, Range::above_up_to(0, 10), "the ratio rule's alpha"),
       get_stopping<&StoppingConfig::alpha>, set_stopping<&StoppingConfig::alpha>},
      {Field::choice("stopping.max_over", "predicted_safe", {"all", "predicted_safe"},
                     "the cells the ratio rule's maximum runs over (safety-aware algorithms)"),
       get_max_over, set_max_over, K::kLegacy, "all", max_over_matters},
  };
  return table;
}

const ModelSetting* find_model_setting(const std::string& key) {
  for (const auto& s : model_settings()) {
    if (s.field.key == key) return &s;
  }
  return nullptr;
}

const config::Field& adapt_field(const std::string& key) {
  if (const ModelSetting* s = find_model_setting(key)) return s->field;
  if (const DeclaredField d = find_option(key); d.field) return *d.field;
  throw InvalidArgument("unknown adapt key '" + key + "' (`safe-ite algorithms` lists every key)");
}

StoppingConfig AdaptConfig::paper_stopping() {
  StoppingConfig s;
  s.max_trials = 30;
  s.ratio_rule = false;
  s.alpha = 0.9;
  return s;
}

namespace {

const DeclaredField& declared(const std::string& key, DeclaredField& out) {
  out = find_option(key);
  if (!out.field) {
    throw InvalidArgument("unknown adapt key '" + key +
                          "' (`safe-ite algorithms` lists every algorithm's options)");
  }
  return out;
}

template <class T>
T from_json_value(const json& v) {
  if constexpr (std::is_same_v<T, std::optional<double>>) {
    return v.is_null() ? std::nullopt : std::optional<double>(v.get<double>());
  } else {
    return v.get<T>();
  }
}

}  // namespace

template <class T>
T AdaptConfig::get(const std::string& key) const {
  DeclaredField d;
  declared(key, d);
  const auto it = options.find(key);
  try {
    return from_json_value<T>(it != options.end() ? it->second : d.field->fallback);
  } catch (const json::exception&) {
    throw InvalidArgument("adapt option '" + key + "' is " + d.field->expected() +
                          ", not of the type asked for");
  }
}

template double AdaptConfig::get<double>(const std::string&) const;
template int AdaptConfig::get<int>(const std::string&) const;
template bool AdaptConfig::get<bool>(const std::string&) const;
template std::string AdaptConfig::get<std::string>(const std::string&) const;
template std::vector<double> AdaptConfig::get<std::vector<double>>(const std::string&) const;
template std::optional<double> AdaptConfig::get<std::optional<double>>(const std::string&) const;

void AdaptConfig::set(const std::string& key, const json& value) {
  DeclaredField d;
  declared(key, d);
  json checked = d.field->check(value);
  if (checked == d.field->fallback) {
    options.erase(key);
  } else {
    options[key] = std::move(checked);
  }
}

void AdaptConfig::set_text(const std::string& key, const std::string& value) {
  if (key == "algorithm") {
    algorithm = parse_algorithm(value);
  } else if (const ModelSetting* s = find_model_setting(key)) {
    s->set(*this, s->field.parse_text(value));
  } else {
    DeclaredField d;
    set(key, declared(key, d).field->parse_text(value));
  }
}

void AdaptConfig::validate() const {
  const auto fail = [](const std::string& what) { throw InvalidArgument("adaptation config: " + what); };
  try {
    (void)find_algorithm(algorithm);
    for (const auto& s : model_settings()) (void)s.field.check(s.get(*this));
    stopping.validate();
    for (const auto& [key, value] : options) {
      DeclaredField d;
      (void)declared(key, d).field->check(value);
    }
    // A section's cross-checks (e.g. stop_b <= the trials) bind the algorithms that use it and any
    // value set explicitly; another algorithm's default must not refuse a short run.
    const std::vector<std::string> used = find_algorithm(algorithm).section_names();
    for (const OptionSection* section : option_sections()) {
      const bool set_here = std::any_of(section->fields.begin(), section->fields.end(),
                                        [&](const config::Field& f) { return options.count(f.key) > 0; });
      if (section->check && (set_here || std::count(used.begin(), used.end(), section->name) > 0))
        section->check(*this);
    }
  } catch (const InvalidArgument& e) {
    fail(e.what());
  }
}

std::string config_fingerprint(const AdaptConfig& config) {
  return io::hex64(io::fnv1a64(to_json(config).dump()));
}

}  // namespace safeite::ite
