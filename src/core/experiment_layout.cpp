#include "safeite/core/experiment_layout.hpp"

#include <cctype>
#include <utility>

namespace safeite {

ExperimentLayout::ExperimentLayout(std::string dir) : dir_(std::move(dir)) {
  while (dir_.size() > 1 && dir_.back() == '/') dir_.pop_back();
}

std::string ExperimentLayout::map(int k) const { return maps_dir() + "/map" + std::to_string(k) + ".h5"; }

std::string ExperimentLayout::algorithm_logs(const std::string& damage, const std::string& algorithm) const {
  return logs_dir() + "/" + damage + "/" + algorithm;
}

std::string ExperimentLayout::run_log(const std::string& damage, const std::string& algorithm, int map,
                                      int replicate) const {
  return algorithm_logs(damage, algorithm) + "/" + run_log_name(map, replicate);
}

std::string ExperimentLayout::run_log_name(int map, int replicate) {
  return "map" + std::to_string(map) + "_rep" + std::to_string(replicate) + ".jsonl";
}

std::optional<ExperimentLayout::RunLogName> ExperimentLayout::parse_run_log_name(
    const std::string& file_name) {
  std::size_t at = 0;
  // A whole number >= 1 written as run_log_name writes it (no sign, no leading zero, fits an int).
  const auto number = [&](int& out) {
    const std::size_t start = at;
    while (at < file_name.size() && at - start < 9 && std::isdigit(static_cast<unsigned char>(file_name[at])))
      ++at;
    if (at == start || file_name[start] == '0') return false;
    out = std::stoi(file_name.substr(start, at - start));
    return true;
  };
  const auto literal = [&](const char* text) {
    const std::string t(text);
    if (file_name.compare(at, t.size(), t) != 0) return false;
    at += t.size();
    return true;
  };
  RunLogName name;
  if (literal("map") && number(name.map) && literal("_rep") && number(name.replicate) && literal(".jsonl") &&
      at == file_name.size())
    return name;
  return std::nullopt;
}

}  // namespace safeite
