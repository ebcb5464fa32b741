// `safe-ite algorithms`: the adaptation algorithms with their options, defaults and ranges, read
// from the registry (src/ite/algorithm_registry.hpp); --json for scripts.

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "safeite/ite/adapt_config.hpp"
#include "safeite/ite/algorithm_registry.hpp"

namespace {

using namespace safeite;

void setup_algorithms(CLI::App& app) {
  auto json = std::make_shared<bool>(false);
  auto fingerprint_of = std::make_shared<std::vector<std::string>>();
  CLI::App* cmd = app.add_subcommand(
      "algorithms",
      "List the adaptation algorithms (adapt --algo, experiment `algorithms:`) with their options, defaults\n"
      "and ranges, and the settings they share; any of them can be set in an adapt: mapping or with\n"
      "`adapt --param KEY=VALUE`.");
  cmd->add_flag("--json", *json,
                "One JSON object: {algorithms: [...], settings: [...], defaults_fingerprint}");
  cmd->add_option(
         "--fingerprint-of", *fingerprint_of,
         "With --json: defaults_fingerprint over these algorithms only (comma-separated), the one an\n"
         "experiment running them records; the listing stays complete")
      ->delimiter(',')
      ->expected(1, -1);
  cmd->callback([json, fingerprint_of] {
    if (!fingerprint_of->empty() && !*json) throw CLI::ValidationError("--fingerprint-of", "needs --json");
    if (*json) {
      nlohmann::json out = {
          {"algorithms", ite::describe_algorithms()},
          {"settings", ite::describe_adapt_keys()},
          {"defaults_fingerprint", fingerprint_of->empty() ? ite::defaults_fingerprint()
                                                           : ite::defaults_fingerprint(*fingerprint_of)}};
      if (!fingerprint_of->empty()) out["defaults_fingerprint_of"] = *fingerprint_of;
      std::cout << out.dump(2) << "\n";
    } else {
      std::cout << ite::algorithms_text();
    }
  });
}

}  // namespace

SAFEITE_REGISTER_COMMAND("", 32, setup_algorithms);
