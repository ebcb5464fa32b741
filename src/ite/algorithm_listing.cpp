// The text of `safe-ite algorithms`: every registered algorithm with its options, then the settings
// every algorithm shares, all from the registry and the field tables.
#include <algorithm>

#include "safeite/ite/algorithm_registry.hpp"

namespace safeite::ite {

namespace {

std::string option_line(const std::string& key, const nlohmann::json& o) {
  return "    " + key + " = " + o.at("default_text").get<std::string>() + "  (" +
         o.at("expected").get<std::string>() + ")\n      " + o.at("doc").get<std::string>() + "\n";
}

}  // namespace

std::string algorithms_text() {
  std::string out;
  for (const auto& a : describe_algorithms()) {
    out += a.at("name").get<std::string>() + " - " + a.at("title").get<std::string>() + "\n  " +
           a.at("description").get<std::string>() + "\n";
    const auto& options = a.at("options");
    if (options.empty()) out += "  options: none of its own\n";
    for (auto it = options.begin(); it != options.end(); ++it) out += option_line(it.key(), it.value());
    out += "\n";
  }
  out += "Settings every algorithm shares (the adapt: mapping, docs/adaptation.md):\n";
  for (const auto& k : describe_adapt_keys()) {
    if (k.at("section") == "model") out += option_line(k.at("key").get<std::string>(), k);
  }
  return out;
}

}  // namespace safeite::ite
