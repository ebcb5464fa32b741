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

namespace {

// Reads file names made of literals and whole numbers >= 1 written as std::to_string writes them
// (no sign, no leading zero, fits an int).
class NameReader {
 public:
  explicit NameReader(const std::string& name) : name_(name) {}
  bool number(int& out) {
    const std::size_t start = at_;
    while (at_ < name_.size() && at_ - start < 9 && std::isdigit(static_cast<unsigned char>(name_[at_])))
      ++at_;
    if (at_ == start || name_[start] == '0') return false;
    out = std::stoi(name_.substr(start, at_ - start));
    return true;
  }
  bool literal(const char* text) {
    const std::string t(text);
    if (name_.compare(at_, t.size(), t) != 0) return false;
    at_ += t.size();
    return true;
  }
  bool done() const { return at_ == name_.size(); }

 private:
  const std::string& name_;
  std::size_t at_ = 0;
};

}  // namespace

std::optional<ExperimentLayout::RunLogName> ExperimentLayout::parse_run_log_name(
    const std::string& file_name) {
  NameReader r(file_name);
  RunLogName name;
  if (r.literal("map") && r.number(name.map) && r.literal("_rep") && r.number(name.replicate) &&
      r.literal(".jsonl") && r.done())
    return name;
  return std::nullopt;
}

std::string ExperimentLayout::shard_record(int index, int count) const {
  return shards_dir() + "/" + shard_record_name(index, count);
}

std::string ExperimentLayout::shard_record_name(int index, int count) {
  return "shard-" + std::to_string(index) + "-of-" + std::to_string(count) + ".json";
}

std::optional<ExperimentLayout::ShardRecordName> ExperimentLayout::parse_shard_record_name(
    const std::string& file_name) {
  NameReader r(file_name);
  ShardRecordName name;
  if (r.literal("shard-") && r.number(name.index) && r.literal("-of-") && r.number(name.count) &&
      r.literal(".json") && r.done() && name.index <= name.count)
    return name;
  return std::nullopt;
}

}  // namespace safeite
