#include "safeite/ite/algorithm_registry.hpp"

#include <algorithm>

#include "rules/builtin.hpp"
#include "safeite/core/error.hpp"
#include "safeite/core/io.hpp"
#include "settings_table.hpp"

namespace safeite::ite {

using nlohmann::json;

namespace {

struct Registry {
  std::vector<std::unique_ptr<AlgorithmInfo>> algorithms;  // stable addresses: sections point into them
  std::vector<const OptionSection*> sections;
};

const OptionSection* section_named(const Registry& r, const std::string& name) {
  for (const OptionSection* s : r.sections) {
    if (s->name == name) return s;
  }
  return nullptr;
}

std::string top_of(const std::string& key) { return key.substr(0, key.find('.')); }
bool dotted(const std::string& key) { return key.find('.') != std::string::npos; }

// A key's top-level name belongs to one owner (the model settings or one section): "stopping" and
// "reference" are groups, so no other section may add "stopping.patience" or "reference".
bool key_taken(const Registry& r, const std::string& key) {
  const std::string top = top_of(key);
  if (top == "algorithm") return true;
  for (const auto& s : model_settings()) {
    if (top_of(s.field.key) == top) return true;
  }
  for (const OptionSection* s : r.sections) {
    for (const auto& f : s->fields) {
      if (top_of(f.key) == top) return true;
    }
  }
  return false;
}

// Within one section: no key twice, and no plain key that is also a group ("x" and "x.y").
bool clashes_within(const OptionSection& section, std::size_t i) {
  const std::string& key = section.fields[i].key;
  for (std::size_t j = 0; j < i; ++j) {
    const std::string& other = section.fields[j].key;
    if (other == key || (top_of(other) == top_of(key) && (!dotted(other) || !dotted(key)))) return true;
  }
  return false;
}

void check_declaration(const Registry& r, const AlgorithmInfo& info) {
  const auto refuse = [&](const std::string& what) {
    throw InvalidArgument("algorithm '" + info.name + "': " + what);
  };
  if (info.name.empty()) throw InvalidArgument("an algorithm needs a name");
  for (const auto& a : r.algorithms) {
    if (a->name == info.name) refuse("an algorithm of this name is already registered");
  }
  if (!info.make) refuse("no factory (make)");
  for (const auto& section : info.sections) {
    if (section_named(r, section.name)) refuse("option section '" + section.name + "' is already declared");
    for (std::size_t i = 0; i < section.fields.size(); ++i) {
      const config::Field& f = section.fields[i];
      if (key_taken(r, f.key) || clashes_within(section, i))
        refuse("option '" + f.key + "' is already declared");
      try {
        (void)f.check(f.fallback);
      } catch (const InvalidArgument& e) {
        refuse(std::string("the default of ") + e.what());
      }
    }
  }
  for (const auto& used : info.uses) {
    if (!section_named(r, used)) refuse("uses option section '" + used + "', which no algorithm declares");
  }
}

void add(Registry& r, AlgorithmInfo info) {
  check_declaration(r, info);
  r.algorithms.push_back(std::make_unique<AlgorithmInfo>(std::move(info)));
  for (const auto& section : r.algorithms.back()->sections) r.sections.push_back(&section);
}

Registry& registry() {
  static Registry r = [] {
    Registry built;
    for (AlgorithmInfo (*make)() : builtin_algorithms()) add(built, make());
    return built;
  }();
  return r;
}

}  // namespace

std::vector<std::string> AlgorithmInfo::section_names() const {
  std::vector<std::string> names;
  for (const auto& s : sections) names.push_back(s.name);
  names.insert(names.end(), uses.begin(), uses.end());
  return names;
}

void register_algorithm(AlgorithmInfo info) { add(registry(), std::move(info)); }

bool has_algorithm(const std::string& name) {
  const auto& all = registry().algorithms;
  return std::any_of(all.begin(), all.end(), [&](const auto& a) { return a->name == name; });
}

const AlgorithmInfo& find_algorithm(const std::string& name) {
  for (const auto& a : registry().algorithms) {
    if (a->name == name) return *a;
  }
  throw InvalidArgument("unknown algorithm '" + name + "' (expected one of " + algorithm_list() + ")");
}

std::vector<std::string> algorithm_names() {
  std::vector<std::string> names;
  for (const auto& a : registry().algorithms) names.push_back(a->name);
  return names;
}

std::string algorithm_list() {
  std::string out;
  for (const auto& n : algorithm_names()) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string parse_algorithm(const std::string& name) { return find_algorithm(name).name; }

std::vector<const OptionSection*> option_sections() { return registry().sections; }

const OptionSection& find_section(const std::string& name) {
  if (const OptionSection* s = section_named(registry(), name)) return *s;
  throw InvalidArgument("unknown option section '" + name + "'");
}

DeclaredField find_option(const std::string& key) {
  for (const OptionSection* s : registry().sections) {
    for (const auto& f : s->fields) {
      if (f.key == key) return {s, &f};
    }
  }
  return {};
}

json describe_algorithms() {
  json out = json::array();
  for (const auto& a : registry().algorithms) {
    json options = json::object();
    for (const auto& name : a->section_names()) {
      for (const auto& f : find_section(name).fields) {
        options[f.key] = {{"default", f.fallback},
                          {"default_text", f.text(f.fallback)},
                          {"expected", f.expected()},
                          {"doc", f.doc},
                          {"section", name}};
      }
    }
    out.push_back({{"name", a->name},
                   {"title", a->title},
                   {"description", a->description},
                   {"safety_aware", a->safety_aware},
                   {"options", options}});
  }
  return out;
}

std::string defaults_fingerprint() { return defaults_fingerprint(algorithm_names()); }

std::string defaults_fingerprint(const std::vector<std::string>& names) {
  json all = json::object();
  for (const auto& name : names) {
    AdaptConfig c;
    c.algorithm = parse_algorithm(name);
    all[name] = to_json(c);
  }
  return io::hex64(io::fnv1a64(all.dump()));
}

}  // namespace safeite::ite
