#include "safeite/qd/map_elites.hpp"

#include <algorithm>
#include <cmath>

#include "safeite/core/error.hpp"

namespace safeite::qd {

bool MapElitesConfig::has_thresholds() const {
  return std::any_of(emitters.begin(), emitters.end(),
                     [](const EmitterConfig& e) { return e.type == EmitterType::kCmaMae; });
}

std::vector<EmitterConfig> MapElitesConfig::emitter_pool() const {
  if (emitters.empty()) {
    EmitterConfig e;
    e.batch_size = batch_size;
    e.variation = variation;
    return {e};
  }
  std::vector<EmitterConfig> pool;
  for (const EmitterConfig& e : emitters) {
    for (std::size_t i = 0; i < e.count; ++i) {
      pool.push_back(e);
      pool.back().count = 1;
    }
  }
  return pool;
}

namespace {
// Most emitters in a pool (each holds an n x n covariance).
constexpr std::size_t kMaxEmitters = 10000;
}  // namespace

void validate(const MapElitesConfig& config) {
  check_range("map_elites: initial_batch", static_cast<double>(config.initial_batch), batch_range());
  check_range("map_elites: batch_size", static_cast<double>(config.batch_size), batch_range());
  validate(config.variation);
  std::size_t pool = 0;
  for (const EmitterConfig& e : config.emitters) {
    validate(e);
    pool += e.count;
  }
  if (pool > kMaxEmitters)
    throw InvalidArgument("map_elites: " + std::to_string(pool) + " emitters, at most " +
                          std::to_string(kMaxEmitters));
  validate(config.scheduler, config.has_emitters() ? pool : 1);
  ThresholdArchive(config.thresholds, 0.0, 0);  // checks the learning rate and threshold_min
}

namespace {

void parse_emitter_keys(const config::Node& node, MapElitesConfig& c) {
  if (node.has("emitters")) {
    for (const char* key : {"batch_size", "variation"}) {
      if (node.has(key)) {
        node.at(key).fail(
            "belongs to each emitter once 'emitters' is given (e.g. emitters: [{type: variation, batch_size: "
            "128, variation: {...}}])");
      }
    }
    const config::Node list = node.at("emitters");
    if (!list.is_sequence() || list.size() == 0)
      list.fail("expected a non-empty list of emitters such as [{type: cma_me, count: 5}]");
    for (const config::Node& item : list.items()) c.emitters.push_back(parse_emitter_config(item));
  }
  for (const char* key : {"scheduler", "thresholds"}) {
    if (node.has(key) && !node.has("emitters"))
      node.at(key).fail("needs 'emitters' (without them: MAP-Elites)");
  }
  if (node.has("scheduler")) c.scheduler = parse_scheduler_config(node.at("scheduler"));
  if (node.has("thresholds")) {
    const config::Node t = node.at("thresholds");
    if (!c.has_thresholds()) t.fail("only cma_mae emitters use thresholds; there is none");
    t.expect_keys({"learning_rate", "threshold_min"});
    c.thresholds.learning_rate =
        t.get_in<double>("learning_rate", Range::probability(), c.thresholds.learning_rate);
    if (t.has("threshold_min"))
      c.thresholds.threshold_min = t.get_in<double>("threshold_min", Range::any_finite());
  }
}

}  // namespace

MapElitesConfig parse_map_elites_config(const config::Node& node) {
  node.expect_keys({"initial_batch", "batch_size", "variation", "emitters", "scheduler", "thresholds"});
  MapElitesConfig c;
  c.initial_batch = node.get_in<std::size_t>("initial_batch", batch_range(), c.initial_batch);
  c.batch_size = node.get_in<std::size_t>("batch_size", batch_range(), c.batch_size);
  if (node.has("variation")) c.variation = parse_variation_config(node.at("variation"));
  parse_emitter_keys(node, c);
  try {
    validate(c);
  } catch (const InvalidArgument& e) {
    node.fail(e.what());
  }
  return c;
}

YAML::Node emitters_yaml_node(const MapElitesConfig& c) {
  YAML::Node node;
  for (const EmitterConfig& e : c.emitters) node["emitters"].push_back(to_yaml_node(e));
  node["scheduler"] = to_yaml_node(c.scheduler);
  if (c.has_thresholds()) {
    node["thresholds"]["learning_rate"] = c.thresholds.learning_rate;
    if (c.thresholds.threshold_min) node["thresholds"]["threshold_min"] = *c.thresholds.threshold_min;
  }
  return node;
}

void parse_emitters_yaml(const std::string& text, MapElitesConfig& c) {
  const config::Node node = config::Node::parse(text, "the map file's emitters");
  node.expect_keys({"emitters", "scheduler", "thresholds"});
  MapElitesConfig parsed;
  parse_emitter_keys(node, parsed);
  c.emitters = parsed.emitters;
  c.scheduler = parsed.scheduler;
  c.thresholds = parsed.thresholds;
  validate(c);
}

YAML::Node to_yaml_node(const MapElitesConfig& c) {
  YAML::Node node;
  node["initial_batch"] = c.initial_batch;
  if (!c.has_emitters()) {
    node["batch_size"] = c.batch_size;
    node["variation"] = to_yaml_node(c.variation);
    return node;
  }
  const YAML::Node e = emitters_yaml_node(c);
  for (const char* key : {"emitters", "scheduler", "thresholds"}) {
    if (e[key]) node[key] = e[key];
  }
  return node;
}

namespace {
Scheduler make_scheduler(const MapElitesConfig& config, std::size_t solution_dim) {
  validate(config);
  std::vector<std::unique_ptr<Emitter>> pool;
  for (const EmitterConfig& e : config.emitter_pool()) pool.push_back(make_emitter(e, solution_dim));
  return Scheduler(config.scheduler, std::move(pool));
}
}  // namespace

MapElites::MapElites(const MapElitesConfig& config, Archive archive, Rng rng)
    : config_(config),
      archive_(std::move(archive)),
      scheduler_(make_scheduler(config_, archive_.solution_dim())),
      rng_(std::move(rng)) {
  if (config_.has_thresholds())
    thresholds_.emplace(config_.thresholds, archive_.config().qd_score_offset, archive_.num_cells());
}

std::size_t MapElites::next_batch_size() const {
  if (state_.batches == 0) return config_.initial_batch;
  std::size_t count = 0;
  for (const std::size_t e : scheduler_.plan()) count += scheduler_.emitter(e).batch_size();
  return count;
}

const std::vector<std::vector<double>>& MapElites::ask() {
  if (pending_) throw StateError("MapElites::ask: the previous batch was not told; call tell() first");
  const std::size_t n = archive_.solution_dim();
  plan_.clear();
  if (state_.batches == 0) {
    batch_.resize(config_.initial_batch);
    for (auto& solution : batch_) {
      solution.resize(n);
      for (double& x : solution) x = rng_.uniform();
    }
  } else {
    plan_ = scheduler_.plan();
    scheduler_.commit(plan_);
    std::size_t count = 0;
    for (const std::size_t e : plan_) count += scheduler_.emitter(e).batch_size();
    batch_.resize(count);
    std::size_t at = 0;
    for (const std::size_t e : plan_) {
      scheduler_.emitter(e).ask(archive_, rng_, &batch_[at]);
      at += scheduler_.emitter(e).batch_size();
    }
  }
  pending_ = true;
  return batch_;
}

void MapElites::count_invalid(const std::string& reason) {
  ++state_.invalid_evaluations;
  const std::string key = reason.empty() ? "unspecified" : reason;
  auto it = state_.invalid_reasons.find(key);
  if (it != state_.invalid_reasons.end()) {
    ++it->second;
  } else if (state_.invalid_reasons.size() < kMaxReasons) {
    state_.invalid_reasons.emplace(key, 1);
  } else {
    ++state_.invalid_reasons["other"];
  }
}

TellSummary MapElites::tell(const std::vector<Evaluation>& results) {
  if (!pending_) throw StateError("MapElites::tell: no pending batch; call ask() first");
  if (results.size() != batch_.size()) {
    throw InvalidArgument("MapElites::tell: got " + std::to_string(results.size()) +
                          " results for a batch of " + std::to_string(batch_.size()) + " solutions");
  }
  const std::size_t nd = archive_.descriptor_dim();
  const std::size_t nm = archive_.measure_dim();
  for (std::size_t i = 0; i < results.size(); ++i) {
    const Evaluation& r = results[i];
    if (r.valid && (r.descriptor.size() != nd || r.measures.size() != nm)) {
      throw InvalidArgument("MapElites::tell: result " + std::to_string(i) + " (eval " +
                            std::to_string(state_.evaluations + i) + ") has " +
                            std::to_string(r.descriptor.size()) + " descriptor values and " +
                            std::to_string(r.measures.size()) + " measures, expected " + std::to_string(nd) +
                            " and " + std::to_string(nm));
    }
  }
  TellSummary summary;
  const std::uint64_t first = state_.evaluations;
  map_feedback_.assign(results.size(), EmitterFeedback{});
  threshold_feedback_.assign(results.size(), EmitterFeedback{});
  for (std::size_t i = 0; i < results.size(); ++i) {
    const Evaluation& r = results[i];
    if (!r.valid) {
      count_invalid(r.reason);
      ++summary.invalid;
      continue;
    }
    bool finite = std::isfinite(r.objective);
    for (std::size_t k = 0; finite && k < nd; ++k) finite = std::isfinite(r.descriptor[k]);
    for (std::size_t k = 0; finite && k < nm; ++k) finite = std::isfinite(r.measures[k]);
    if (!finite) {
      count_invalid("non-finite objective, descriptor or measure");
      ++summary.invalid;
      continue;
    }
    const AddResult added =
        archive_.add(batch_[i].data(), r.objective, r.descriptor.data(), r.measures.data(), first + i);
    map_feedback_[i] = {true, added.status, added.delta};
    if (thresholds_) {
      const ThresholdResult t = thresholds_->add(added.cell, r.objective);
      threshold_feedback_[i] = {true, t.status, t.value};
    }
    switch (added.status) {
      case AddStatus::kNew:
        ++summary.new_cells;
        break;
      case AddStatus::kImproved:
        ++summary.improved;
        break;
      default:
        ++summary.not_added;
    }
  }
  tell_emitters();
  state_.evaluations += results.size();
  ++state_.batches;
  pending_ = false;
  return summary;
}

void MapElites::tell_emitters() {
  std::size_t at = 0;
  for (const std::size_t e : plan_) {
    Emitter& emitter = scheduler_.emitter(e);
    const std::size_t k = emitter.batch_size();
    const EmitterFeedback* feedback =
        (emitter.uses_thresholds() ? threshold_feedback_ : map_feedback_).data() + at;
    emitter.tell(archive_, rng_, &batch_[at], feedback);
    std::size_t added = 0;
    for (std::size_t j = 0; j < k; ++j)
      added += feedback[j].valid && feedback[j].status != AddStatus::kNotAdded;
    scheduler_.record(e, k, added);
    at += k;
  }
}

EmitterCheckpoint MapElites::emitter_state() const {
  if (pending_)
    throw StateError("MapElites::emitter_state: a batch is pending; checkpoint between tell() and ask()");
  EmitterCheckpoint c;
  scheduler_.save(c.scheduler);
  for (std::size_t i = 0; i < scheduler_.size(); ++i) {
    c.emitters.emplace_back();
    scheduler_.emitter(i).save(c.emitters.back());
  }
  if (thresholds_) thresholds_->save(c.thresholds);
  return c;
}

void MapElites::restore_emitters(const EmitterCheckpoint& c) {
  if (pending_) throw StateError("MapElites::restore_emitters: a batch is pending");
  if (c.emitters.size() != scheduler_.size()) {
    throw InvalidArgument("emitter state: " + std::to_string(c.emitters.size()) +
                          " emitters, the config has " + std::to_string(scheduler_.size()));
  }
  scheduler_.load(c.scheduler);
  for (std::size_t i = 0; i < scheduler_.size(); ++i) {
    try {
      scheduler_.emitter(i).load(c.emitters[i]);
    } catch (const InvalidArgument& e) {
      throw InvalidArgument("emitter " + std::to_string(i) + ": " + e.what());
    }
  }
  if (thresholds_) thresholds_->load(c.thresholds);
}

MapElitesState MapElites::state() const {
  if (pending_) throw StateError("MapElites::state: a batch is pending; checkpoint between tell() and ask()");
  MapElitesState s = state_;
  s.rng_state = rng_.state();
  return s;
}

void MapElites::restore(const MapElitesState& state) {
  if (pending_) throw StateError("MapElites::restore: a batch is pending");
  Rng rng;
  rng.set_state(state.rng_state);
  rng_ = rng;
  state_ = state;
  state_.rng_state.clear();
}

}  // namespace safeite::qd
