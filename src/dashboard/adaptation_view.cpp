#include "safeite/dashboard/adaptation_view.hpp"

#include <cmath>

#include "safeite/bo/feasibility.hpp"
#include "safeite/core/error.hpp"
#include "safeite/core/io.hpp"
#include "safeite/ite/adapter.hpp"

namespace safeite::dashboard {

using nlohmann::json;

namespace {

json map_json(const MapData& m) {
  const qd::Archive& a = m.file->archive;
  const auto& cfg = a.config();
  json j = {{"path", m.path},
            {"hash", m.hash},
            {"elites", a.size()},
            {"archive_type", qd::archive_type_name(cfg.type)}};
  j["dimensions"] = json::array();
  for (const auto& d : cfg.dimensions)
    j["dimensions"].push_back({{"name", d.name}, {"bins", d.bins}, {"lower", d.lower}, {"upper", d.upper}});
  j["measures"] = cfg.measure_names;
  const auto& meta = m.file->metadata;
  j["threshold"] =
      meta.has_number("safety_threshold") ? json(meta.number("safety_threshold")) : json(nullptr);
  std::string measure = "safety";
  if (auto it = meta.extra.find("safety_threshold_measure"); it != meta.extra.end()) {
    if (const auto* s = std::get_if<std::string>(&it->second)) measure = *s;
  }
  j["threshold_measure"] = measure;
  json cells = json::array(), speed = json::array();
  std::vector<json> coords(cfg.dimensions.size(), json::array());
  std::vector<json> values(cfg.measure_names.size(), json::array());
  for (const std::size_t cell : a.filled_cells()) {
    cells.push_back(cell);
    speed.push_back(a.objective(cell));
    // A grid cell's bins; a CVT cell's centroid (it has no bins).
    if (a.is_cvt()) {
      const std::vector<double> c = a.cell_centre(cell);
      for (std::size_t k = 0; k < c.size(); ++k) coords[k].push_back(c[k]);
    } else {
      const std::vector<int> c = a.cell_coords(cell);
      for (std::size_t k = 0; k < c.size(); ++k) coords[k].push_back(c[k]);
    }
    const double* v = a.measures_data(cell);
    for (std::size_t k = 0; k < values.size(); ++k) values[k].push_back(v[k]);
  }
  j["cell"] = std::move(cells);
  j["speed"] = std::move(speed);
  j[a.is_cvt() ? "centroids" : "coords"] = coords;
  j["values"] = json::object();
  for (std::size_t k = 0; k < values.size(); ++k) j["values"][cfg.measure_names[k]] = std::move(values[k]);
  return j;
}

json unavailable(const std::string& reason) { return {{"available", false}, {"reason", reason}}; }

json proposal_json(const ite::Proposal& p) {
  json predictions = json::object();
  for (const auto& [name, pr] : p.predictions) predictions[name] = {{"mean", pr.mean}, {"sigma", pr.sigma}};
  return {{"trial", p.trial},
          {"cell", p.cell},
          {"descriptor", p.descriptor},
          {"predictions", predictions},
          {"p_safe", p.p_feasible},
          {"acquisition", p.acquisition},
          {"feasibility_only", p.feasibility_only},
          {"threshold_fallback", p.threshold_fallback}};
}

// The Adapter of the logged run with every logged trial replayed into it.
ite::Adapter replayed_adapter(const MapData& map, const LogState& state) {
  const json& config = state.log.contents().header.config;
  if (!config.is_object() || !config.contains("adapt"))
    throw InvalidArgument("the log header's config has no resolved \"adapt\" settings");
  const ite::AdaptConfig cfg = ite::adapt_config_from_json(config.at("adapt"));
  const auto measures = config.at("safety_measures").get<std::vector<std::string>>();
  const auto thresholds = config.at("thresholds").get<std::vector<double>>();
  ite::Adapter adapter(ite::map_prior_from_archive(map.file->archive, measures, thresholds, map.hash), cfg,
                       state.log.contents().header.seed);
  for (const ite::TrialRecord& trial : state.log.contents().trials) adapter.replay(trial);
  return adapter;
}

}  // namespace

MapData load_map(const std::string& path) {
  MapData m;
  m.path = path;
  m.file = std::make_shared<const qd::ArchiveFile>(qd::load_archive(path));
  if (m.file->archive.empty()) throw InvalidArgument(path + ": the map is empty (no elite)");
  m.hash = io::hex64(io::fnv1a64(io::read_file(path)));
  m.json = map_json(m);
  return m;
}

json models_after(const MapData& map, const LogState& state) {
  if (!state.log.has_header()) return unavailable("the log has no header yet");
  const std::string& map_hash = state.log.contents().header.map_hash;
  if (map_hash != map.hash)
    return unavailable("the log was written for another map (hash " + map_hash + ", this map's is " +
                       map.hash + ")");
  const std::string& algorithm = state.log.contents().header.algorithm;
  if (ite::has_algorithm(algorithm) && ite::find_algorithm(algorithm).candidates)
    return unavailable(algorithm + "'s models are over its own candidates, not the map's cells");
  try {
    ite::Adapter adapter = replayed_adapter(map, state);
    const auto& speed = adapter.speed_model().posterior();
    std::vector<const gp::Posterior*> constraints;
    for (std::size_t i = 0; i < adapter.thresholds().size(); ++i)
      constraints.push_back(&adapter.constraint_model(i).posterior());
    const Eigen::VectorXd log_pf = bo::log_probability_of_feasibility(constraints, speed.size());
    const double scale = adapter.speed_scale();
    const double threshold = adapter.thresholds()[0];
    const double cscale =
        adapter.config().constraint_scale.size() > 0 ? adapter.config().constraint_scale[0] : 1.0;
    json j = {{"available", true}, {"trials", state.log.contents().trials.size()}};
    json cell = json::array(), mean = json::array(), sigma = json::array(), p_safe = json::array(),
         safety = json::array();
    for (Eigen::Index i = 0; i < speed.size(); ++i) {
      cell.push_back(adapter.prior().cells[static_cast<std::size_t>(i)]);
      mean.push_back(speed.mean(i) * scale);
      sigma.push_back(std::sqrt(speed.variance(i)) * scale);
      p_safe.push_back(std::exp(log_pf(i)));
      safety.push_back(threshold - constraints[0]->mean(i) * cscale);
    }
    j["cell"] = std::move(cell);
    j["speed_mean"] = std::move(mean);
    j["speed_sigma"] = std::move(sigma);
    j["p_safe"] = std::move(p_safe);
    j["safety_mean"] = std::move(safety);
    j["proposal"] = nullptr;
    if (!state.log.contents().summary && !adapter.done()) j["proposal"] = proposal_json(adapter.ask());
    return j;
  } catch (const std::exception& e) {
    return unavailable(std::string("cannot replay the log into the models: ") + e.what());
  }
}

}  // namespace safeite::dashboard
