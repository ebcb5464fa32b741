#pragma once
// Self-registering subcommands of the `safe-ite` CLI. Each cmd_*.cpp file adds
// its subcommand(s) with SAFEITE_REGISTER_COMMAND, so that areas of the CLI
// (eval, map, adapt, bench, ...) live in their own files.
//
// A command's callback throws safeite::Error (or a subclass) on bad input or
// failure; main() prints "safe-ite: error: <message>" and exits with 1.
// Command-line syntax errors exit with 2.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "safeite/core/data_dir.hpp"

namespace safeite::app {

// `parent` is "" for a top-level subcommand, or a group created in main.cpp:
// "map" (`safe-ite map <name>`) or "bench" (`safe-ite bench <name>`).
// `order` sorts commands in --help.
struct CommandSpec {
  std::string parent;
  int order;
  std::function<void(CLI::App&)> setup;
};

std::vector<CommandSpec>& command_registry();

// A seed: a non-negative integer (CLI11 would silently wrap "-1" into 2^64 - 1 for unsigned options).
inline const CLI::Validator kSeed(
    [](std::string& value) -> std::string {
      if (value.empty() || value.find_first_not_of("0123456789") != std::string::npos) {
        return "a seed must be a non-negative integer, got '" + value + "'";
      }
      return {};
    },
    "SEED", "seed");

// Numbers with readable messages (CLI11's PositiveNumber prints "not in range 0.000000 to 1797693...").
inline CLI::Validator number_check(const std::string& what, bool (*ok)(double)) {
  return CLI::Validator(
      [what, ok](std::string& value) -> std::string {
        double x = 0;
        std::size_t used = 0;
        try {
          x = std::stod(value, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != value.size() || used == 0) return "expected a number, got '" + value + "'";
        if (!ok(x)) return "expected " + what + ", got '" + value + "'";
        return {};
      },
      what, what);
}
inline const CLI::Validator kPositive = number_check("a number > 0", [](double x) { return x > 0; });
inline const CLI::Validator kNonNegative = number_check("a number >= 0", [](double x) { return x >= 0; });
inline const CLI::Validator kUnitInterval =
    number_check("a number in [0, 1]", [](double x) { return x >= 0 && x <= 1; });

// A file argument that may also be a built-in name (`--robot icub_crawler`, `--config quick`):
// replaced by the resolved path (safeite/core/data_dir.hpp); an existing path always wins.
// `folder` is "configs" (robots, map configs) or "experiments" (presets).
inline CLI::Validator builtin_or_file(const std::string& folder) {
  return CLI::Validator(
      [folder](std::string& value) -> std::string {
        try {
          value = data::resolve(value, folder, "");
        } catch (const std::exception& e) {
          return std::string(e.what()).substr(2);  // drop resolve's empty "<what>: " prefix
        }
        return {};  // a missing path is left to the option's file check or its reader
      },
      "FILE|NAME", "builtin_or_file");
}

// The built-in names of a folder, for --help: "quick, paper, perf". --help must work even when no
// data folder is found, so that case reads "none found".
inline std::string builtin_list(const std::string& folder) {
  std::string text;
  try {
    for (const std::string& name : data::builtin_names(folder)) text += (text.empty() ? "" : ", ") + name;
  } catch (const std::exception&) {
  }
  return text.empty() ? "none found" : text;
}

// An old spelling of a renamed flag: still recognised (hidden from --help) only to be refused with a
// syntax error (exit 2) that names the new spelling, e.g. "--robot-config: renamed; use --robot FILE".
// (A callback, not a validator: CLI11 drops a hidden option's name from a validator's message.)
inline void add_renamed_option(CLI::App* cmd, const std::string& old_name, const std::string& hint) {
  cmd->add_option_function<std::string>(
         old_name, [old_name, hint](const std::string&) { throw CLI::ValidationError(old_name, hint); })
      ->group("");
}

struct CommandRegistration {
  CommandRegistration(std::string parent, int order, std::function<void(CLI::App&)> setup) {
    command_registry().push_back({std::move(parent), order, std::move(setup)});
  }
};

}  // namespace safeite::app

#define SAFEITE_CONCAT_INNER(a, b) a##b
#define SAFEITE_CONCAT(a, b) SAFEITE_CONCAT_INNER(a, b)
#define SAFEITE_REGISTER_COMMAND(parent, order, setup_fn)                                              \
  static ::safeite::app::CommandRegistration SAFEITE_CONCAT(safeite_command_, __LINE__)(parent, order, \
                                                                                        setup_fn)
