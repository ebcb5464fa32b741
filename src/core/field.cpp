#include "safeite/core/field.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "safeite/core/error.hpp"

namespace safeite::config {

using nlohmann::json;

Field Field::number(std::string key, double fallback, Range range, std::string doc) {
  Field f;
  f.key = std::move(key);
  f.kind = FieldKind::kNumber;
  f.fallback = fallback;
  f.range = range;
  f.doc = std::move(doc);
  return f;
}

Field Field::count(std::string key, long long fallback, Range range, std::string doc) {
  Field f = number(std::move(key), 0.0, range, std::move(doc));
  f.kind = FieldKind::kCount;
  f.range.integer = true;
  f.fallback = fallback;
  return f;
}

Field Field::flag(std::string key, bool fallback, std::string doc) {
  Field f = number(std::move(key), 0.0, Range::any_finite(), std::move(doc));
  f.kind = FieldKind::kFlag;
  f.fallback = fallback;
  return f;
}

Field Field::choice(std::string key, std::string fallback, std::vector<std::string> choices,
                    std::string doc) {
  Field f = number(std::move(key), 0.0, Range::any_finite(), std::move(doc));
  f.kind = FieldKind::kChoice;
  f.fallback = std::move(fallback);
  f.choices = std::move(choices);
  return f;
}

Field Field::numbers(std::string key, std::vector<double> fallback, Range element, std::size_t min_size,
                     std::string doc) {
  Field f = number(std::move(key), 0.0, element, std::move(doc));
  f.kind = FieldKind::kNumberList;
  f.fallback = std::move(fallback);
  f.min_size = min_size;
  return f;
}

Field Field::optional_number(std::string key, std::string null_word, Range range, std::string doc) {
  Field f = number(std::move(key), 0.0, range, std::move(doc));
  f.kind = FieldKind::kOptionalNumber;
  f.fallback = nullptr;
  f.null_word = std::move(null_word);
  return f;
}

std::vector<std::string> Field::path() const {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t dot = key.find('.'); dot != std::string::npos; dot = key.find('.', start)) {
    parts.push_back(key.substr(start, dot - start));
    start = dot + 1;
  }
  parts.push_back(key.substr(start));
  return parts;
}

namespace {

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

bool is_plain_number(const json& v) { return v.is_number() && !v.is_boolean(); }

}  // namespace

std::string Field::expected() const {
  switch (kind) {
    case FieldKind::kNumber:
    case FieldKind::kCount:
      return range.text();
    case FieldKind::kFlag:
      return "true or false";
    case FieldKind::kChoice:
      return "one of " + joined(choices);
    case FieldKind::kNumberList:
      return "a list of numbers (" + range.text() + ")" +
             (min_size > 0 ? ", at least " + std::to_string(min_size) : "");
    case FieldKind::kOptionalNumber:
      return range.text() + (null_word.empty() ? "" : " or " + null_word);
  }
  return "?";
}

std::string Field::text(const json& value) const {
  if (value.is_null()) return null_word.empty() ? "unset" : null_word;
  if (value.is_string()) return value.get<std::string>();
  if (is_plain_number(value)) return number_text(value.get<double>());
  if (value.is_array()) {
    std::string out;
    for (const auto& v : value) out += (out.empty() ? "" : ", ") + text(v);
    return "[" + out + "]";
  }
  return value.dump();
}

json Field::check(const json& v) const {
  const auto refuse = [&]() -> json {
    // text(), not dump(): JSON has no NaN, and dump() would print one as null.
    throw InvalidArgument(key + ": expected " + expected() + ", got " + (v.is_string() ? v.dump() : text(v)));
  };
  const auto in_range = [&](const json& x) { return is_plain_number(x) && range.contains(x.get<double>()); };
  switch (kind) {
    case FieldKind::kNumber:
      return in_range(v) ? json(v.get<double>()) : refuse();
    case FieldKind::kCount:
      return in_range(v) ? json(static_cast<long long>(v.get<double>())) : refuse();
    case FieldKind::kFlag:
      return v.is_boolean() ? v : refuse();
    case FieldKind::kChoice:
      return v.is_string() && std::count(choices.begin(), choices.end(), v.get<std::string>()) ? v : refuse();
    case FieldKind::kNumberList: {
      const json list = v.is_array() ? v : json::array({v});
      if (list.size() < min_size) return refuse();
      json out = json::array();
      for (const auto& x : list) out.push_back(in_range(x) ? json(x.get<double>()) : refuse());
      return out;
    }
    case FieldKind::kOptionalNumber:
      if (v.is_null() || (v.is_string() && !null_word.empty() && v.get<std::string>() == null_word))
        return nullptr;
      return in_range(v) ? json(v.get<double>()) : refuse();
  }
  return refuse();
}

namespace {

// A number from a YAML scalar through the one number parser (range.hpp): the type's limits, then
// the range, with its message ("expected [0, 30], got 1e400").
json scalar_number(const Node& node, const Range& range, bool whole) {
  std::string problem;
  const std::string text = node.yaml().Scalar();
  if (whole) {
    if (const auto v = try_parse_number<long>(text, range, &problem)) return static_cast<long long>(*v);
  } else if (const auto v = try_parse_number<double>(text, range, &problem)) {
    return *v;
  }
  node.fail(problem);
}

}  // namespace

json Field::read(const Node& node) const {
  if (node.is_map()) node.fail("expected " + expected() + ", got a mapping");
  const auto scalar_text = [&] { return node.is_scalar() ? node.yaml().Scalar() : std::string(); };
  switch (kind) {
    case FieldKind::kNumber:
    case FieldKind::kCount:
      if (!node.is_scalar()) node.fail("expected " + expected() + ", got a list");
      return scalar_number(node, range, kind == FieldKind::kCount);
    case FieldKind::kOptionalNumber:
      if (!node.valid() || (!null_word.empty() && scalar_text() == null_word)) return nullptr;
      if (!node.is_scalar()) node.fail("expected " + expected() + ", got a list");
      return scalar_number(node, range, false);
    case FieldKind::kNumberList: {
      json list = json::array();
      if (node.is_scalar()) return check(json::array({scalar_number(node, range, false)}));
      for (const Node& item : node.items()) {
        if (!item.is_scalar()) item.fail("expected a number (" + range.text() + ")");
        list.push_back(scalar_number(item, range, false));
      }
      if (list.size() < min_size) node.fail("expected " + expected() + ", got " + text(list));
      return list;
    }
    case FieldKind::kFlag:
      if (scalar_text() == "true" || scalar_text() == "false") return scalar_text() == "true";
      break;
    case FieldKind::kChoice:
      if (std::count(choices.begin(), choices.end(), scalar_text())) return scalar_text();
      break;
  }
  node.fail("expected " + expected() + ", got " + (node.is_scalar() ? "'" + scalar_text() + "'" : "a list"));
}

json Field::parse_text(const std::string& text_value) const {
  const Node root = Node::parse("value: " + text_value, "--param " + key + "=" + text_value);
  return read(Node(root.yaml()["value"], root.origin(), key));
}

std::vector<std::string> top_level_keys(const std::vector<const Field*>& fields) {
  std::vector<std::string> keys;
  for (const Field* f : fields) {
    const std::string top = f->path().front();
    if (std::find(keys.begin(), keys.end(), top) == keys.end()) keys.push_back(top);
  }
  return keys;
}

std::vector<std::string> nested_keys(const std::vector<const Field*>& fields, const std::string& group) {
  std::vector<std::string> keys;
  for (const Field* f : fields) {
    const auto p = f->path();
    if (p.size() == 2 && p[0] == group) keys.push_back(p[1]);
  }
  return keys;
}

std::optional<Node> find_node(const Node& mapping, const std::vector<std::string>& path) {
  // Recursion, not assignment: assigning a YAML::Node writes into the tree it refers to.
  const std::function<std::optional<Node>(const Node&, std::size_t)> descend =
      [&](const Node& at, std::size_t i) -> std::optional<Node> {
    if (i == path.size()) return at;
    if (!at.is_map() || !at.has(path[i])) return std::nullopt;
    return descend(at.at(path[i]), i + 1);
  };
  return descend(mapping, 0);
}

const json* find_path(const json& object, const std::vector<std::string>& path) {
  const json* at = &object;
  for (const auto& part : path) {
    if (!at->is_object()) return nullptr;
    const auto it = at->find(part);
    if (it == at->end()) return nullptr;
    at = &*it;
  }
  return at;
}

void set_path(json& object, const std::vector<std::string>& path, json value) {
  json* at = &object;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) at = &(*at)[path[i]];
  (*at)[path.back()] = std::move(value);
}

}  // namespace safeite::config
