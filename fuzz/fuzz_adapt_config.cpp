// Fuzzes the adaptation config (ite::parse_adapt_config, AdaptConfig::validate, and the JSON round
// trip stored in trial-log headers): any YAML must parse or throw safeite::Error; a config that
// validates must survive to_json -> adapt_config_from_json unchanged.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "fuzz_util.hpp"
#include "safeite/core/config.hpp"
#include "safeite/core/error.hpp"
#include "safeite/ite/adapt_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace safeite;
  ite::AdaptConfig cfg;
  try {
    const auto root = config::Node::parse(fuzz::as_string(data, size), "fuzz.yaml");
    cfg = ite::parse_adapt_config(root.has("adapt") ? root.at("adapt") : root);
    cfg.validate();
  } catch (const Error&) {
    return 0;
  }
  const auto j = ite::to_json(cfg);
  ite::AdaptConfig back;
  try {
    back = ite::adapt_config_from_json(j);
  } catch (const Error&) {
    std::abort();  // a valid config must read back from its own JSON
  }
  if (ite::to_json(back) != j) std::abort();
  return 0;
}
