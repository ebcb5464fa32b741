// Fuzzes the map config (qd::parse_archive_config, qd::parse_map_elites_config): any YAML must
// parse or throw safeite::Error; an archive config that parses must read back from its own
// canonical YAML (qd::to_yaml) to the same text.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "fuzz_util.hpp"
#include "safeite/core/config.hpp"
#include "safeite/core/error.hpp"
#include "safeite/qd/archive_config.hpp"
#include "safeite/qd/map_elites.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace safeite;
  config::Node root;
  try {
    root = config::Node::parse(fuzz::as_string(data, size), "fuzz.yaml");
  } catch (const Error&) {
    return 0;
  }
  try {
    if (root.has("map_elites")) qd::parse_map_elites_config(root.at("map_elites"));
  } catch (const Error&) {
  }
  qd::ArchiveConfig archive;
  try {
    archive = qd::parse_archive_config(root.has("archive") ? root.at("archive") : root);
  } catch (const Error&) {
    return 0;
  }
  // Names with quotes, backslashes or control characters must round-trip too (once a bug:
  // fuzz/regressions/map_config/).
  const std::string yaml = qd::to_yaml(archive);
  try {
    const auto back = qd::parse_archive_config(config::Node::parse(yaml, "to_yaml"));
    if (qd::to_yaml(back) != yaml) std::abort();
  } catch (const Error&) {
    std::abort();  // the canonical YAML of a valid config must parse
  }
  return 0;
}
