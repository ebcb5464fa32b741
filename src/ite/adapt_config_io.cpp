// AdaptConfig in and out: the `adapt:` YAML mapping, the JSON of log headers, and the key listing,
// all driven by the two field tables (settings_table.hpp and the registered option sections).
#include <algorithm>

#include "safeite/core/error.hpp"
#include "safeite/ite/adapt_config.hpp"
#include "safeite/ite/algorithm_registry.hpp"
#include "settings_table.hpp"

namespace safeite::ite {

using config::Field;
using nlohmann::json;

namespace {

std::vector<const Field*> every_field() {
  std::vector<const Field*> fields;
  for (const auto& s : model_settings()) fields.push_back(&s.field);
  for (const OptionSection* section : option_sections()) {
    for (const auto& f : section->fields) fields.push_back(&f);
  }
  return fields;
}

void expect_known_keys(const config::Node& node) {
  const std::vector<const Field*> fields = every_field();
  std::vector<std::string> top = config::top_level_keys(fields);
  top.insert(top.begin(), "algorithm");
  node.expect_keys(top);
  for (const auto& group : top) {
    const std::vector<std::string> nested = config::nested_keys(fields, group);
    if (!nested.empty() && node.has(group)) node.at(group).expect_keys(nested);
  }
}

bool section_written(const OptionSection& section, const AdaptConfig& c,
                     const std::vector<std::string>& used) {
  if (section.always_written || std::count(used.begin(), used.end(), section.name)) return true;
  return std::any_of(section.fields.begin(), section.fields.end(),
                     [&](const Field& f) { return c.options.count(f.key) > 0; });
}

void read_model_setting(const json& j, const ModelSetting& s, AdaptConfig& c) {
  if (const json* v = config::find_path(j, s.field.path())) {
    s.set(c, s.field.check(*v));
  } else if (s.in_log == ModelSetting::InLog::kLegacy) {
    s.set(c, s.field.check(s.legacy));
  } else if (s.in_log == ModelSetting::InLog::kRequired) {
    throw InvalidArgument("missing key '" + s.field.key + "'");
  }
}

void read_section(const json& j, const OptionSection& section, bool used, AdaptConfig& c) {
  for (const Field& f : section.fields) {
    if (const json* v = config::find_path(j, f.path())) {
      c.set(f.key, *v);
    } else if (section.always_written) {
      throw InvalidArgument("missing key '" + f.key + "'");
    } else if (const auto old = section.absent_in_old_logs.find(f.key);
               used && old != section.absent_in_old_logs.end()) {
      c.set(f.key, old->second);
    }
  }
}

}  // namespace

AdaptConfig parse_adapt_config(const config::Node& node) {
  AdaptConfig c;
  expect_known_keys(node);
  if (node.has("algorithm")) {
    try {
      c.algorithm = parse_algorithm(node.get<std::string>("algorithm"));
    } catch (const InvalidArgument& e) {
      node.at("algorithm").fail(e.what());
    }
  }
  for (const auto& s : model_settings()) {
    if (const auto at = config::find_node(node, s.field.path())) s.set(c, s.field.read(*at));
  }
  for (const OptionSection* section : option_sections()) {
    for (const Field& f : section->fields) {
      if (const auto at = config::find_node(node, f.path())) c.set(f.key, f.read(*at));
    }
  }
  try {
    c.validate();
  } catch (const InvalidArgument& e) {
    node.fail(e.what());
  }
  return c;
}

json to_json(const AdaptConfig& c) {
  json j = {{"algorithm", c.algorithm}};
  for (const auto& s : model_settings()) {
    if (!s.written || s.written(c)) config::set_path(j, s.field.path(), s.get(c));
  }
  const std::vector<std::string> used = find_algorithm(c.algorithm).section_names();
  for (const OptionSection* section : option_sections()) {
    if (!section_written(*section, c, used)) continue;
    for (const Field& f : section->fields) {
      const auto it = c.options.find(f.key);
      config::set_path(j, f.path(), it != c.options.end() ? it->second : f.fallback);
    }
  }
  return j;
}

AdaptConfig adapt_config_from_json(const json& j) {
  AdaptConfig c;
  try {
    if (!j.is_object()) throw InvalidArgument("expected an object, got " + j.dump());
    const json* algorithm = config::find_path(j, {"algorithm"});
    if (!algorithm || !algorithm->is_string()) throw InvalidArgument("missing key 'algorithm'");
    c.algorithm = parse_algorithm(algorithm->get<std::string>());
    for (const auto& s : model_settings()) read_model_setting(j, s, c);
    const std::vector<std::string> used = find_algorithm(c.algorithm).section_names();
    for (const OptionSection* section : option_sections()) {
      read_section(j, *section, std::count(used.begin(), used.end(), section->name) > 0, c);
    }
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(std::string("adaptation config (JSON): ") + e.what());
  }
  c.validate();
  return c;
}

json describe_adapt_keys() {
  json keys = json::array();
  const auto describe = [&](const Field& f, const std::string& section) {
    keys.push_back({{"key", f.key},
                    {"section", section},
                    {"default", f.fallback},
                    {"default_text", f.text(f.fallback)},
                    {"expected", f.expected()},
                    {"doc", f.doc}});
  };
  for (const auto& s : model_settings()) describe(s.field, "model");
  for (const OptionSection* section : option_sections()) {
    for (const Field& f : section->fields) describe(f, section->name);
  }
  return keys;
}

}  // namespace safeite::ite
