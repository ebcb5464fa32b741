#pragma once
// Which emitters make the next batch (pyribs' schedulers). Round robin: `active` emitters per
// batch in turn (all of them by default, which is pyribs' Scheduler). Bandit: pyribs'
// BanditScheduler (after Cully 2021, "Multi-Emitter MAP-Elites"): `active` emitters chosen by UCB1
// (Auer et al. 2002) over the pool, success = a solution added to the emitter's archive; an active
// emitter stays until it restarts (reselect: terminated) or is reconsidered every batch (all).

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "safeite/core/config.hpp"
#include "safeite/qd/emitter.hpp"
#include "safeite/qd/state_bag.hpp"

namespace safeite::qd {

enum class SchedulerType { kRoundRobin, kBandit };

struct SchedulerConfig {
  SchedulerType type = SchedulerType::kRoundRobin;
  std::size_t active = 0;     // emitters per batch; 0 = all (round robin only)
  double zeta = 0.05;         // bandit: weight of UCB1's exploration term
  bool reselect_all = false;  // bandit: reconsider every active emitter each batch
};

// Throws InvalidArgument naming the bad field; `emitters` is the pool size.
void validate(const SchedulerConfig& config, std::size_t emitters);
SchedulerConfig parse_scheduler_config(const config::Node& node);
YAML::Node to_yaml_node(const SchedulerConfig& config);

class Scheduler {
 public:
  Scheduler(const SchedulerConfig& config, std::vector<std::unique_ptr<Emitter>> emitters);

  // The emitters of the next batch, in batch order; no side effect (MapElites sizes its budget
  // with it).
  std::vector<std::size_t> plan() const;
  // Fixes plan() as the current batch's emitters.
  void commit(const std::vector<std::size_t>& plan);
  // After the batch was told to the emitters: counts each one's successes.
  void record(std::size_t emitter, std::size_t solutions, std::size_t added);

  std::size_t size() const { return emitters_.size(); }
  Emitter& emitter(std::size_t i) { return *emitters_[i]; }
  const Emitter& emitter(std::size_t i) const { return *emitters_[i]; }
  const SchedulerConfig& config() const { return config_; }
  const std::vector<std::uint64_t>& selections() const { return selections_; }
  const std::vector<std::uint64_t>& successes() const { return successes_; }

  void save(StateBag& bag) const;
  void load(const StateBag& bag);

 private:
  std::vector<std::uint8_t> next_active() const;

  SchedulerConfig config_;
  std::vector<std::unique_ptr<Emitter>> emitters_;
  std::uint64_t cursor_ = 0;                 // round robin: the next emitter
  std::vector<std::uint8_t> active_;         // bandit
  std::vector<std::int64_t> restarts_seen_;  // bandit: emitters' restarts at the last plan
  std::vector<std::uint64_t> selections_;    // solutions asked of each emitter
  std::vector<std::uint64_t> successes_;     // of those, added to its archive
};

}  // namespace safeite::qd
