// Mutated bridge answers and mutated log files: the only failures allowed are
// the documented ones (RobotError, IoError), never another exception type.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "safeite/core/error.hpp"
#include "safeite/core/io.hpp"
#include "safeite/core/rng.hpp"
#include "safeite/ite/protocol.hpp"
#include "safeite/ite/trial_log.hpp"

namespace fs = std::filesystem;
using namespace safeite;
using namespace safeite::ite;

namespace {

// Deletes, duplicates, replaces or inserts a few bytes, biased towards JSON syntax.
std::string mutate(std::string text, Rng& rng) {
  static const std::string kAlphabet = "{}[]\":,-+.eE0123456789 truefalsnNaI\\\n";
  const int edits = 1 + static_cast<int>(rng.below(4));
  for (int i = 0; i < edits; ++i) {
    const std::size_t at = text.empty() ? 0 : rng.below(text.size());
    const char c = kAlphabet[rng.below(kAlphabet.size())];
    switch (rng.below(4)) {
      case 0:
        if (!text.empty()) text.erase(at, 1);
        break;
      case 1:
        text.insert(at, 1, c);
        break;
      case 2:
        if (!text.empty()) text[at] = c;
        break;
      default:
        if (!text.empty()) text.insert(at, text.substr(at, 1 + rng.below(8)));
        break;
    }
  }
  return text;
}

}  // namespace

TEST(Robustness, MutatedAnswersOnlyRaiseRobotError) {
  const std::vector<std::string> seeds = {
      R"({"speed": 0.12, "safety": [1.5, 0.25], "ok": true, "trial": 3})",
      R"({"ok": false, "message": "abort"})",
      R"({"hello": "safe-ite-bridge", "protocol": 1, "robot": "x"})",
  };
  const TrialRequest request{3, 42, {0.5}, {0.1}};
  Rng rng(2026);
  int parsed = 0;
  for (int i = 0; i < 20000; ++i) {
    const std::string line = mutate(seeds[rng.below(seeds.size())], rng);
    try {
      parse_answer(line, request, 2);
      ++parsed;
    } catch (const RobotError&) {
    }
    try {
      parse_hello(line);
    } catch (const RobotError&) {
    }
  }
  EXPECT_GT(parsed, 0);  // some mutations stay valid answers
}

TEST(Robustness, MutatedLogsOnlyRaiseIoError) {
  const fs::path dir = fs::temp_directory_path() / ("safeite_robust_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string good = std::string(SAFEITE_ITE_DATA_DIR) + "/trial_log_v1.jsonl";
  const std::string text = io::read_file(good);
  Rng rng(7);
  int readable = 0;
  for (int i = 0; i < 1000; ++i) {
    // A fresh file each time: truncating a file in place makes ext4 flush it on close (slow).
    const std::string path = (dir / ("log" + std::to_string(i) + ".jsonl")).string();
    {
      std::ofstream out(path, std::ios::binary);
      out << mutate(text, rng);
    }
    try {
      read_trial_log(path);
      ++readable;
    } catch (const IoError&) {
    }
    fs::remove(path);
  }
  EXPECT_GT(readable, 0);
  fs::remove_all(dir);
}
