#pragma once
// YAML configuration access with error messages that name the file and the key
// path ("configs/robot.yaml: episode.duration: expected a number, got 'abc'").
// Configs are parsed once into plain structs with defaults; this is the one
// place that touches yaml-cpp.

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <string>
#include <vector>

#include "safeite/core/error.hpp"
#include "safeite/core/range.hpp"

namespace safeite::config {

class Node {
 public:
  // Loads a YAML file; throws ConfigError naming the file if missing or malformed.
  static Node load_file(const std::string& path);
  // Parses YAML text; `origin` names it in error messages.
  static Node parse(const std::string& text, const std::string& origin);

  Node() = default;
  Node(YAML::Node node, std::string origin, std::string path);

  bool valid() const { return node_.IsDefined() && !node_.IsNull(); }
  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }
  bool has(const std::string& key) const;
  std::size_t size() const;

  // Child by key; throws ConfigError if missing (use has() for optional keys).
  Node at(const std::string& key) const;
  // Child by sequence index.
  Node at(std::size_t index) const;
  // Sequence elements.
  std::vector<Node> items() const;
  // Map keys in file order.
  std::vector<std::string> keys() const;

  // Rejects keys other than `allowed` (catches typos such as "duraton").
  void expect_keys(std::initializer_list<const char*> allowed) const;
  void expect_keys(const std::vector<std::string>& allowed) const;

  // This scalar converted to T (double, int, long, std::uint64_t, bool,
  // std::string, or std::vector of those). Numbers must be finite.
  template <class T>
  T as() const;
  // Required key.
  template <class T>
  T get(const std::string& key) const {
    return at(key).as<T>();
  }
  // Optional key with a default.
  template <class T>
  T get(const std::string& key, const T& fallback) const {
    return has(key) ? at(key).as<T>() : fallback;
  }

  // A number with its declared range (safeite/core/range.hpp): this scalar as T (int, long,
  // std::uint64_t, double, or a std::vector of them, each element checked), refusing what is not a
  // number, does not fit in T or lies outside `range` with ConfigError
  // "<origin>: <path>: expected <range>, got <value>" (e.g. "c.yaml: evaluations: expected
  // 1..1000000000, got 1e12"). Declare the range where the key is read:
  //   c.evaluations = node.get_in<std::uint64_t>("evaluations", limits::evaluations(), c.evaluations);
  template <class T>
  T as_in(const Range& range) const;
  // Required key.
  template <class T>
  T get_in(const std::string& key, const Range& range) const {
    return at(key).as_in<T>(range);
  }
  // Optional key with a default (the default is not checked).
  template <class T>
  T get_in(const std::string& key, const Range& range, const T& fallback) const {
    return has(key) ? at(key).as_in<T>(range) : fallback;
  }

  // Throws ConfigError "<origin>: <path>: <message>".
  [[noreturn]] void fail(const std::string& message) const;

  const std::string& path() const { return path_; }
  const std::string& origin() const { return origin_; }
  const YAML::Node& yaml() const { return node_; }

 private:
  YAML::Node node_;
  std::string origin_;
  std::string path_;
};

// YAML text of a node (for writing the resolved config next to results).
std::string to_yaml(const YAML::Node& node);

// `s` as a YAML double-quoted scalar ("..."), escaping '"', '\\' and control characters, so that
// any string reads back unchanged. Plain text comes out as "text".
std::string yaml_double_quoted(const std::string& s);

}  // namespace safeite::config
