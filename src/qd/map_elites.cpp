#include "safeite/qd/map_elites.hpp"

#include <cmath>

#include "safeite/core/error.hpp"

namespace safeite::qd {

void validate(const MapElitesConfig& config) {
  check_range("map_elites: initial_batch", static_cast<double>(config.initial_batch), batch_range());
  check_range("map_elites: batch_size", static_cast<double>(config.batch_size), batch_range());
  validate(config.variation);
}

MapElitesConfig parse_map_elites_config(const config::Node& node) {
  node.expect_keys({"initial_batch", "batch_size", "variation"});
  MapElitesConfig c;
  c.initial_batch = node.get_in<std::size_t>("initial_batch", batch_range(), c.initial_batch);
  c.batch_size = node.get_in<std::size_t>("batch_size", batch_range(), c.batch_size);
  if (node.has("variation")) c.variation = parse_variation_config(node.at("variation"));
  return c;
}

YAML::Node to_yaml_node(const MapElitesConfig& c) {
  YAML::Node node;
  node["initial_batch"] = c.initial_batch;
  node["batch_size"] = c.batch_size;
  node["variation"] = to_yaml_node(c.variation);
  return node;
}

MapElites::MapElites(const MapElitesConfig& config, Archive archive, Rng rng)
    : config_(config), variation_(config.variation), archive_(std::move(archive)), rng_(std::move(rng)) {
  validate(config_);
}

std::size_t MapElites::next_batch_size() const {
  return state_.batches == 0 ? config_.initial_batch : config_.batch_size;
}

const std::vector<std::vector<double>>& MapElites::ask() {
  if (pending_) throw StateError("MapElites::ask: the previous batch was not told; call tell() first");
  const std::size_t n = archive_.solution_dim();
  const std::size_t count = next_batch_size();
  batch_.resize(count);
  const bool random = state_.batches == 0 || archive_.empty();
  const auto& filled = archive_.filled_cells();
  for (auto& solution : batch_) {
    solution.resize(n);
    if (random) {
      for (double& x : solution) x = rng_.uniform();
      continue;
    }
    const double* parent = archive_.solution_data(filled[rng_.below(filled.size())]);
    const double* other =
        variation_.needs_second_parent() ? archive_.solution_data(filled[rng_.below(filled.size())]) : parent;
    variation_.apply(parent, other, solution.data(), n, rng_);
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
  state_.evaluations += results.size();
  ++state_.batches;
  pending_ = false;
  return summary;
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
