#include "safeite/qd/scheduler.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "safeite/core/error.hpp"

namespace safeite::qd {

void validate(const SchedulerConfig& c, std::size_t emitters) {
  if (c.active > emitters) {
    throw InvalidArgument("scheduler: active is " + std::to_string(c.active) + " but there are only " +
                          std::to_string(emitters) + " emitters");
  }
  if (c.type == SchedulerType::kBandit && c.active == 0)
    throw InvalidArgument("scheduler: a bandit needs active >= 1 (how many emitters make each batch)");
  check_range("scheduler: zeta", c.zeta, Range::closed(0, 1e6));
}

SchedulerConfig parse_scheduler_config(const config::Node& node) {
  SchedulerConfig c;
  const std::string type = node.get<std::string>("type", "round_robin");
  if (type == "round_robin") {
    node.expect_keys({"type", "active"});
  } else if (type == "bandit") {
    c.type = SchedulerType::kBandit;
    node.expect_keys({"type", "active", "zeta", "reselect"});
  } else {
    node.at("type").fail("expected round_robin or bandit, got '" + type + "'");
  }
  c.active = node.get_in<std::size_t>("active", Range::count(0, 100000), c.active);
  c.zeta = node.get_in<double>("zeta", Range::closed(0, 1e6), c.zeta);
  const std::string reselect = node.get<std::string>("reselect", "terminated");
  if (reselect != "terminated" && reselect != "all")
    node.at("reselect").fail("expected terminated or all, got '" + reselect + "'");
  c.reselect_all = reselect == "all";
  return c;
}

YAML::Node to_yaml_node(const SchedulerConfig& c) {
  YAML::Node node;
  node["type"] = c.type == SchedulerType::kBandit ? "bandit" : "round_robin";
  node["active"] = c.active;
  if (c.type == SchedulerType::kBandit) {
    node["zeta"] = c.zeta;
    node["reselect"] = c.reselect_all ? "all" : "terminated";
  }
  return node;
}

Scheduler::Scheduler(const SchedulerConfig& config, std::vector<std::unique_ptr<Emitter>> emitters)
    : config_(config), emitters_(std::move(emitters)) {
  if (emitters_.empty()) throw InvalidArgument("scheduler: no emitter");
  validate(config_, emitters_.size());
  active_.assign(emitters_.size(), 0);
  restarts_seen_.assign(emitters_.size(), 0);
  selections_.assign(emitters_.size(), 0);
  successes_.assign(emitters_.size(), 0);
}

std::vector<std::uint8_t> Scheduler::next_active() const {
  const std::size_t n = emitters_.size();
  std::vector<std::uint8_t> active = active_;
  std::vector<std::uint8_t> reselect(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::int64_t r = emitters_[i]->restarts();
    reselect[i] = active[i] && (config_.reselect_all || r < 0 || r > restarts_seen_[i]);
  }
  // The first batch takes the first `active` emitters of the pool (as pyribs does).
  std::size_t count = static_cast<std::size_t>(std::count(active.begin(), active.end(), 1));
  for (std::size_t i = 0; i < n && count < config_.active; ++i) {
    if (!active[i]) {
      active[i] = 1;
      reselect[i] = 0;
      ++count;
    }
  }
  if (std::none_of(reselect.begin(), reselect.end(), [](std::uint8_t r) { return r != 0; })) return active;
  // UCB1: success rate + zeta sqrt(ln(total selections) / selections); never selected first.
  // (pyribs takes the log of the total successes; Auer et al.'s UCB1 counts plays.)
  double total = 0.0;
  for (const std::uint64_t s : selections_) total += static_cast<double>(s);
  std::vector<double> ucb(n, std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < n; ++i) {
    if (selections_[i] == 0) continue;
    const double plays = static_cast<double>(selections_[i]);
    ucb[i] = successes_[i] / plays + config_.zeta * std::sqrt(std::log(total) / plays);
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (reselect[i]) active[i] = 0;
  }
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return ucb[a] > ucb[b]; });
  count = static_cast<std::size_t>(std::count(active.begin(), active.end(), 1));
  for (const std::size_t i : order) {
    if (count >= config_.active) break;
    if (!active[i]) {
      active[i] = 1;
      ++count;
    }
  }
  return active;
}

std::vector<std::size_t> Scheduler::plan() const {
  const std::size_t n = emitters_.size();
  std::vector<std::size_t> plan;
  if (config_.type == SchedulerType::kRoundRobin) {
    const std::size_t k = config_.active == 0 ? n : config_.active;
    for (std::size_t j = 0; j < k; ++j) plan.push_back((cursor_ + j) % n);
    return plan;
  }
  const std::vector<std::uint8_t> active = next_active();
  for (std::size_t i = 0; i < n; ++i) {
    if (active[i]) plan.push_back(i);
  }
  return plan;
}

void Scheduler::commit(const std::vector<std::size_t>& plan) {
  if (config_.type == SchedulerType::kRoundRobin) {
    cursor_ = (cursor_ + plan.size()) % emitters_.size();
    return;
  }
  active_ = next_active();
  for (std::size_t i = 0; i < emitters_.size(); ++i) restarts_seen_[i] = emitters_[i]->restarts();
}

void Scheduler::record(std::size_t emitter, std::size_t solutions, std::size_t added) {
  selections_.at(emitter) += solutions;
  successes_.at(emitter) += added;
}

void Scheduler::save(StateBag& bag) const {
  bag.put("cursor", cursor_);
  bag.put("active", std::vector<std::uint64_t>(active_.begin(), active_.end()));
  std::vector<std::uint64_t> seen;
  for (const std::int64_t r : restarts_seen_) seen.push_back(static_cast<std::uint64_t>(r + 1));
  bag.put("restarts_seen_plus_one", std::move(seen));
  bag.put("selections", selections_);
  bag.put("successes", successes_);
}

void Scheduler::load(const StateBag& bag) {
  const std::size_t n = emitters_.size();
  cursor_ = bag.count("cursor");
  if (cursor_ >= n) throw InvalidArgument("scheduler state: cursor out of range");
  const auto& active = bag.counts("active", n);
  const auto& seen = bag.counts("restarts_seen_plus_one", n);
  selections_ = bag.counts("selections", n);
  successes_ = bag.counts("successes", n);
  for (std::size_t i = 0; i < n; ++i) {
    if (active[i] > 1) throw InvalidArgument("scheduler state: active flags must be 0 or 1");
    if (successes_[i] > selections_[i])
      throw InvalidArgument("scheduler state: more successes than selections");
    active_[i] = static_cast<std::uint8_t>(active[i]);
    restarts_seen_[i] = static_cast<std::int64_t>(seen[i]) - 1;
  }
}

}  // namespace safeite::qd
