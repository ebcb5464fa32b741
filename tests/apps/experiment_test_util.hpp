#pragma once
// Helpers of the experiment tests: a scratch folder per test, a tiny experiment preset, running
// the safe-ite binary and reading CSV files.

#include <map>
#include <string>
#include <vector>

namespace safeite::test {

struct CommandResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// Runs `safe-ite ARGS` (arguments are shell words, already quoted where needed).
CommandResult run_safe_ite(const std::string& args);
// A fresh, empty folder under the build tree named after `name`.
std::string scratch_dir(const std::string& name);
void write_text(const std::string& path, const std::string& text);
std::string read_text(const std::string& path);

// A tiny experiment: 1 map of a few hundred short evaluations, 2 damages x 4 algorithms x 2
// replicates = 16 runs of 5 trials. `map_path` empty: the default <out>/maps/map1.h5.
std::string tiny_preset(const std::string& map_path = "");

using CsvRow = std::map<std::string, std::string>;
std::vector<CsvRow> read_csv(const std::string& path);

}  // namespace safeite::test
