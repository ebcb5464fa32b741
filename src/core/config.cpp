#include "safeite/core/config.hpp"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>

namespace safeite::config {

namespace {
std::string child_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string scalar_text(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}

template <class T>
T convert_scalar(const Node& n, const char* expected) {
  if (!n.yaml().IsScalar()) n.fail(std::string("expected ") + expected + ", got " + scalar_text(n.yaml()));
  try {
    return n.yaml().as<T>();
  } catch (const YAML::Exception&) {
    n.fail(std::string("expected ") + expected + ", got " + scalar_text(n.yaml()));
  }
}
}  // namespace

Node Node::load_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open file (does it exist?)");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse(buffer.str(), path);
}

Node Node::parse(const std::string& text, const std::string& origin) {
  try {
    YAML::Node root = YAML::Load(text);
    if (!root.IsMap()) {
      throw ConfigError(origin + ": expected a YAML mapping at the top level, got " + scalar_text(root));
    }
    return Node(root, origin, "");
  } catch (const YAML::Exception& e) {
    throw ConfigError(origin + ": malformed YAML at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

Node::Node(YAML::Node node, std::string origin, std::string path)
    : node_(std::move(node)), origin_(std::move(origin)), path_(std::move(path)) {}

bool Node::has(const std::string& key) const {
  if (!node_.IsMap()) return false;
  const YAML::Node child = node_[key];
  return child.IsDefined() && !child.IsNull();
}

std::size_t Node::size() const { return node_.IsSequence() || node_.IsMap() ? node_.size() : 0; }

Node Node::at(const std::string& key) const {
  if (!node_.IsMap()) fail("expected a mapping with key '" + key + "', got " + scalar_text(node_));
  const YAML::Node child = node_[key];
  if (!child.IsDefined() || child.IsNull()) {
    throw ConfigError(origin_ + ": missing required key '" + child_path(path_, key) + "'");
  }
  return Node(child, origin_, child_path(path_, key));
}

Node Node::at(std::size_t index) const {
  if (!node_.IsSequence()) fail("expected a list, got " + scalar_text(node_));
  if (index >= node_.size()) fail("index " + std::to_string(index) + " out of range");
  return Node(node_[index], origin_, path_ + "[" + std::to_string(index) + "]");
}

std::vector<Node> Node::items() const {
  if (!node_.IsSequence()) fail("expected a list, got " + scalar_text(node_));
  std::vector<Node> out;
  out.reserve(node_.size());
  for (std::size_t i = 0; i < node_.size(); ++i) out.push_back(at(i));
  return out;
}

std::vector<std::string> Node::keys() const {
  if (!node_.IsMap()) fail("expected a mapping, got " + scalar_text(node_));
  std::vector<std::string> out;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) fail("keys must be plain strings, got " + scalar_text(kv.first) + " as a key");
    out.push_back(kv.first.Scalar());
  }
  return out;
}

void Node::expect_keys(std::initializer_list<const char*> allowed) const {
  expect_keys(std::vector<std::string>(allowed.begin(), allowed.end()));
}

void Node::expect_keys(const std::vector<std::string>& allowed) const {
  for (const auto& key : keys()) {
    bool known = false;
    for (const auto& a : allowed) known = known || a == key;
    if (!known) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw ConfigError(origin_ + ": unknown key '" + child_path(path_, key) + "' (allowed: " + list + ")");
    }
  }
}

void Node::fail(const std::string& message) const {
  throw ConfigError(origin_ + ": " + (path_.empty() ? std::string("<top>") : path_) + ": " + message);
}

template <>
double Node::as<double>() const {
  const auto v = convert_scalar<double>(*this, "a number");
  if (!std::isfinite(v)) fail("expected a finite number, got " + scalar_text(node_));
  return v;
}
template <>
int Node::as<int>() const {
  return convert_scalar<int>(*this, "an integer");
}
template <>
long Node::as<long>() const {
  return convert_scalar<long>(*this, "an integer");
}
template <>
std::uint64_t Node::as<std::uint64_t>() const {
  const std::string& s = node_.IsScalar() ? node_.Scalar() : std::string();
  if (!s.empty() && s[0] == '-') fail("expected a non-negative integer, got '" + s + "'");
  return convert_scalar<std::uint64_t>(*this, "a non-negative integer");
}
template <>
bool Node::as<bool>() const {
  return convert_scalar<bool>(*this, "true or false");
}
template <>
std::string Node::as<std::string>() const {
  return convert_scalar<std::string>(*this, "a string");
}

namespace {
template <class T>
std::vector<T> as_vector(const Node& n) {
  std::vector<T> out;
  for (const auto& item : n.items()) out.push_back(item.as<T>());
  return out;
}
}  // namespace

template <>
std::vector<double> Node::as<std::vector<double>>() const {
  return as_vector<double>(*this);
}
template <>
std::vector<int> Node::as<std::vector<int>>() const {
  return as_vector<int>(*this);
}
template <>
std::vector<std::uint64_t> Node::as<std::vector<std::uint64_t>>() const {
  return as_vector<std::uint64_t>(*this);
}
template <>
std::vector<std::string> Node::as<std::vector<std::string>>() const {
  return as_vector<std::string>(*this);
}

namespace {
template <class T>
T scalar_in(const Node& n, const Range& range) {
  if (!n.yaml().IsScalar()) n.fail("expected " + range_text<T>(range) + ", got " + scalar_text(n.yaml()));
  std::string problem;
  const std::optional<T> v = try_parse_number<T>(n.yaml().Scalar(), range, &problem);
  if (!v) n.fail(problem);
  return *v;
}

template <class T>
std::vector<T> vector_in(const Node& n, const Range& range) {
  std::vector<T> out;
  for (const auto& item : n.items()) out.push_back(scalar_in<T>(item, range));
  return out;
}
}  // namespace

#define SAFEITE_CONFIG_AS_IN(T)                                          \
  template <>                                                            \
  T Node::as_in<T>(const Range& range) const {                           \
    return scalar_in<T>(*this, range);                                   \
  }                                                                      \
  template <>                                                            \
  std::vector<T> Node::as_in<std::vector<T>>(const Range& range) const { \
    return vector_in<T>(*this, range);                                   \
  }
SAFEITE_CONFIG_AS_IN(int)
SAFEITE_CONFIG_AS_IN(long)
SAFEITE_CONFIG_AS_IN(unsigned long)
SAFEITE_CONFIG_AS_IN(double)
#undef SAFEITE_CONFIG_AS_IN

std::string to_yaml(const YAML::Node& node) {
  YAML::Emitter out;
  out << node;
  return std::string(out.c_str()) + "\n";
}

std::string yaml_double_quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7f) {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[u >> 4];
      out += hex[u & 0xf];
    } else {
      out += c;
    }
  }
  return out + "\"";
}

}  // namespace safeite::config
