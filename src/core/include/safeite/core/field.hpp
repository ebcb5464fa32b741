#pragma once
// A declared configuration field: its key, its kind, its default, its range and one line of help.
// One declaration serves every way a value enters or leaves: YAML (read, with the file and key in
// the error), JSON (logs, Python dicts, `--param KEY=VALUE`), help texts and defaults listings. A
// table of fields is the one place a config record lists its keys (as qd/archive_file.cpp does for
// the map file's datasets).

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "safeite/core/config.hpp"
#include "safeite/core/range.hpp"

namespace safeite::config {

enum class FieldKind {
  kNumber,          // a finite double within `range`
  kCount,           // a whole number within `range` (stored as a JSON integer)
  kFlag,            // true / false
  kChoice,          // one of `choices`
  kNumberList,      // a list of numbers within `range`; a single number reads as a list of one
  kOptionalNumber,  // a number within `range`, or unset (null, or `null_word` in YAML)
};

struct Field {
  std::string key;  // in its mapping; a dotted key ("reference.speed") lives in a nested mapping
  FieldKind kind = FieldKind::kNumber;
  nlohmann::json fallback;            // the default, in its JSON form
  Range range = Range::any_finite();  // numbers, counts and list elements
  std::vector<std::string> choices;   // kChoice
  std::string null_word;              // kOptionalNumber: the YAML word that leaves it unset ("map_max")
  std::size_t min_size = 0;           // kNumberList: fewest elements
  std::string doc;                    // one line: what the value does, with its unit

  static Field number(std::string key, double fallback, Range range, std::string doc);
  static Field count(std::string key, long long fallback, Range range, std::string doc);
  static Field flag(std::string key, bool fallback, std::string doc);
  static Field choice(std::string key, std::string fallback, std::vector<std::string> choices,
                      std::string doc);
  static Field numbers(std::string key, std::vector<double> fallback, Range element, std::size_t min_size,
                       std::string doc);
  static Field optional_number(std::string key, std::string null_word, Range range, std::string doc);

  // The value at `node` (the field's own node, not its parent), checked; ConfigError naming the file
  // and key otherwise.
  nlohmann::json read(const Node& node) const;
  // A value in JSON form checked and normalised (a number for a list becomes a list of one);
  // InvalidArgument "<key>: expected ..., got ..." otherwise.
  nlohmann::json check(const nlohmann::json& value) const;
  // The JSON value of YAML-like text, as typed on a command line ("0.3", "true", "observed",
  // "[0.2, 0.3]", "map_max"), checked.
  nlohmann::json parse_text(const std::string& text) const;
  // What the value must be, for help texts: "a number >= 0", "one of observed, predicted".
  std::string expected() const;
  // A value as a person types it: 0.05, [0.25], observed, map_max.
  std::string text(const nlohmann::json& value) const;

  // The dotted key's parts: "reference.speed" -> {"reference", "speed"}.
  std::vector<std::string> path() const;
};

// The top-level keys of a table (the first part of each key, in order, without repeats), for
// Node::expect_keys.
std::vector<std::string> top_level_keys(const std::vector<const Field*>& fields);
// The keys a nested mapping `group` may hold ("stopping" -> max_trials, ratio_rule, ...).
std::vector<std::string> nested_keys(const std::vector<const Field*>& fields, const std::string& group);

// The node of a dotted key's path under `mapping`, if every part is there (and not null).
std::optional<Node> find_node(const Node& mapping, const std::vector<std::string>& path);

// The value of a dotted key inside a JSON object: nullptr if absent.
const nlohmann::json* find_path(const nlohmann::json& object, const std::vector<std::string>& path);
// Sets a dotted key inside a JSON object, creating the nested objects.
void set_path(nlohmann::json& object, const std::vector<std::string>& path, nlohmann::json value);

}  // namespace safeite::config
