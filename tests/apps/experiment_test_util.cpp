#include "experiment_test_util.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace safeite::test {

namespace fs = std::filesystem;

std::string read_text(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot read " + path);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f << text;
  if (!f) throw std::runtime_error("cannot write " + path);
}

std::string scratch_dir(const std::string& name) {
  const fs::path dir = fs::path(SAFEITE_BINARY_DIR) / "tests" / "apps" / "scratch" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

CommandResult run_safe_ite(const std::string& args) {
  static int counter = 0;
  const fs::path base = fs::path(SAFEITE_BINARY_DIR) / "tests" / "apps" / "scratch";
  fs::create_directories(base);
  const std::string stem =
      (base / ("cmd_" + std::to_string(::getpid()) + "_" + std::to_string(counter++))).string();
  const std::string cmd =
      std::string(SAFEITE_BINARY_DIR) + "/apps/safe-ite " + args + " >" + stem + ".out 2>" + stem + ".err";
  const int rc = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.out = read_text(stem + ".out");
  r.err = read_text(stem + ".err");
  fs::remove(stem + ".out");
  fs::remove(stem + ".err");
  return r;
}

std::string tiny_preset(const std::string& map_path) {
  std::string yaml = std::string("maps:\n  config: ") + SAFEITE_SOURCE_DIR +
                     "/configs/map_icub_crawler.yaml\n"
                     "  seeds: [7]\n"
                     "  evaluations: 300\n"
                     "  initial_batch: 200\n"
                     "  episode_duration: 1.5\n";
  if (!map_path.empty()) yaml += "  paths: [" + map_path + "]\n";
  yaml +=
      "damages: [locked_shoulder, combined]\n"
      "algorithms: [ite, moite, site, site-delta]\n"
      "replicates: 2\n"
      "seed: 3\n"
      "trials: 5\n"
      "noise: true\n"
      "adapt: {length_scale: 0.1, constraint_scale: 0.25}\n";
  return yaml;
}

std::vector<CsvRow> read_csv(const std::string& path) {
  std::istringstream in(read_text(path));
  std::string line;
  std::vector<std::string> header;
  std::vector<CsvRow> rows;
  auto split = [](const std::string& l) {
    std::vector<std::string> f;
    std::string cur;
    bool quoted = false;
    for (char ch : l) {
      if (ch == '"') {
        quoted = !quoted;
      } else if (ch == ',' && !quoted) {
        f.push_back(cur);
        cur.clear();
      } else {
        cur += ch;
      }
    }
    f.push_back(cur);
    return f;
  };
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto f = split(line);
    if (header.empty()) {
      header = f;
      continue;
    }
    if (f.size() != header.size())
      throw std::runtime_error(path + ": a row with " + std::to_string(f.size()) + " fields");
    CsvRow row;
    for (std::size_t i = 0; i < f.size(); ++i) row[header[i]] = f[i];
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace safeite::test
