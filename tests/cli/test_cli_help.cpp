// Every subcommand's --help, found by walking `safe-ite --help` recursively (no hand-kept list):
// each exits 0 and prints a usage line naming the command. Nothing is simulated.
#include <algorithm>
#include <cstdio>

#include "cli_fixture.hpp"

using namespace cli;

namespace {

// The names listed under "Subcommands:" in a CLI11 help text: lines indented by exactly two spaces
// (a description's continuation lines are indented further), up to the next blank line.
std::vector<std::string> subcommands(const std::string& help) {
  std::vector<std::string> names;
  std::istringstream in(help);
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.rfind("Subcommands:", 0) == 0) {
      inside = true;
    } else if (inside && line.empty()) {
      inside = false;
    } else if (inside && line.size() > 2 && line.compare(0, 2, "  ") == 0 && line[2] != ' ') {
      names.push_back(line.substr(2, line.find(' ', 2) - 2));
    }
  }
  return names;
}

// Checks `safe-ite <command> --help` and the help of every subcommand under it; returns how many
// subcommands it visited.
int walk(const std::string& command, const fs::path& dir) {
  const Result r = run(kBin + command + " --help", dir);
  EXPECT_EQ(r.code, 0) << "safe-ite" << command << " --help: " << r.err;
  const std::string usage = "Usage: " + kBin + command;
  EXPECT_NE(r.out.find(usage), std::string::npos) << "no '" << usage << "' in:\n" << r.out;
  int count = 0;
  for (const std::string& name : subcommands(r.out)) count += 1 + walk(command + " " + name, dir);
  return count;
}

}  // namespace

TEST(CliHelp, EverySubcommandHasAWorkingHelp) {
  const fs::path dir = fs::path(SAFEITE_BINARY_DIR) / "test_cli_help";
  fs::create_directories(dir);
  const int count = walk("", dir);
  // The walk must find the groups and their members (map build, map transfer, bench gp...): a
  // parser that found nothing would pass every check above.
  EXPECT_GE(count, 12) << "subcommands found";
  const Result map = run(kBin + " map --help", dir);
  for (const std::string name : {"build", "show", "transfer"}) {
    const auto names = subcommands(map.out);
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << "map " << name << " not found";
  }
  std::printf("walked %d subcommands\n", count);
}
