#include "safeite/pipeline/adaptation.hpp"

#include <iostream>

#include "safeite/core/config.hpp"
#include "safeite/core/error.hpp"
#include "safeite/core/log.hpp"
#include "safeite/ite/bridge_robot.hpp"
#include "safeite/ite/manual_robot.hpp"
#include "safeite/pipeline/revalidation_config.hpp"
#include "safeite/pipeline/sim_robot.hpp"
#include "safeite/sim/damage.hpp"
#ifdef SAFEITE_HAVE_DDS
#include "safeite/dds/dds_robot.hpp"
#include "safeite/dds/names.hpp"
#endif

namespace safeite::pipeline {

ite::AdaptConfig resolve_adapt_config(const AdaptRequest& o, std::vector<std::string>& measures) {
  ite::AdaptConfig cfg;
  if (!o.config.empty()) {
    const auto root = config::Node::load_file(o.config);
    root.expect_keys({"adapt", "safety_measures", "revalidation"});
    if (root.has("adapt")) cfg = ite::parse_adapt_config(root.at("adapt"));
    measures = root.get<std::vector<std::string>>("safety_measures", {});
  }
  if (!o.algo.empty()) cfg.algorithm = ite::parse_algorithm(o.algo);
  if (o.trials) cfg.stopping.max_trials = *o.trials;
  if (!o.thresholds.empty()) cfg.thresholds = o.thresholds;
  if (o.constraint_scale) cfg.constraint_scale = {*o.constraint_scale};
  if (o.delta) cfg.set("delta", *o.delta);
  if (o.kappa) cfg.set("kappa", *o.kappa);
  if (o.stop_alpha) {
    cfg.stopping.ratio_rule = true;
    cfg.stopping.alpha = *o.stop_alpha;
  }
  for (const std::string& param : o.params) {
    const auto eq = param.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw InvalidArgument("--param: expected KEY=VALUE (a key of the adapt: mapping), got '" + param + "'");
    }
    try {
      cfg.set_text(param.substr(0, eq), param.substr(eq + 1));
    } catch (const Error& e) {
      // A value's refusal already names its origin (`--param KEY=VALUE: ...`); an unknown key's does not.
      const std::string what = e.what();
      const std::string origin = "--param " + param + ": ";
      throw InvalidArgument(what.rfind(origin, 0) == 0 ? what : origin + what);
    }
  }
  cfg.validate();
  return cfg;
}

ite::RevalidationPlan resolve_revalidation_plan(const AdaptRequest& o) {
  ite::RevalidationPlan plan = default_revalidation_plan(o.robot_mode);
  std::string what = "--revalidate-noise-free";
  if (!o.config.empty()) {
    const auto root = config::Node::load_file(o.config);
    if (root.has("revalidation")) {
      plan = parse_revalidation_plan(root.at("revalidation"), plan);
      what = o.config + ": revalidation.noise_free";
    }
  }
  if (o.revalidate) plan.noisy = *o.revalidate;
  if (o.revalidate_noise_free) {
    plan.noise_free = *o.revalidate_noise_free;
    what = "--revalidate-noise-free";
  }
  check_revalidation_plan(plan, o.robot_mode, what);
  return plan;
}

std::unique_ptr<ite::Robot> make_sim_robot(const AdaptRequest& o, const MapForAdaptation& map,
                                           const std::vector<std::string>& safety_measures,
                                           const std::vector<double>& thresholds,
                                           std::unique_ptr<sim::RobotModel>& model,
                                           nlohmann::json& robot_json) {
  if (o.damage.empty()) throw InvalidArgument("the simulated robot needs --damage NAME|FILE (or 'intact')");
  std::string robot_path;
  model = std::make_unique<sim::RobotModel>(load_robot_for(map, o.robot_config, &robot_path));
  // the gap is drawn from the run's seed, so a resume draws it again the same (the header checks it)
  const sim::Damage damage = sim::Damage::named(*model, o.damage, o.gap, o.seed);
  const sim::NoiseConfig noise = o.noise ? model->config().noise : sim::NoiseConfig{};
  // The map's episode length, so that the trials measure what the map's elites were rated on.
  robot_json = sim_robot_json(robot_path, o.damage, o.noise, map.episode_duration, damage.gap(),
                              model->hash(), model->config().physics.to_json());
  return std::make_unique<SimRobot>(*model, damage, safety_measures, thresholds, noise, o.seed,
                                    map.episode_duration);
}

namespace {

// The robot of the request and what the log header records of it.
std::unique_ptr<ite::Robot> make_robot(const AdaptRequest& o, Adaptation& a, const ite::Adapter& adapter,
                                       nlohmann::json& robot_json) {
  const std::vector<double>& thresholds = adapter.thresholds();
  const std::vector<std::string>& names = adapter.prior().safety_names;
  if (o.robot_mode == "sim") {
    if (o.damage.empty()) throw InvalidArgument("--robot-mode sim needs --damage NAME|FILE (or 'intact')");
    return make_sim_robot(o, a.map, names, thresholds, a.sim_robot, robot_json);
  }
  if (!o.gap.empty())
    throw InvalidArgument("--gap perturbs the simulated robot: it needs --robot-mode sim, not " +
                          o.robot_mode);
  robot_json = {{"mode", o.robot_mode}};
  if (!o.damage.empty()) robot_json["damage"] = o.damage;
  if (o.robot_mode == "bridge") {
    if (o.robot_cmd.empty())
      throw InvalidArgument("--robot-mode bridge needs --robot-cmd \"COMMAND\" or tcp://HOST:PORT");
    ite::BridgeOptions bo;
    bo.safety_count = thresholds.size();
    bo.timeout_s = o.timeout;
    robot_json["command"] = o.robot_cmd;
    robot_json["timeout_s"] = o.timeout;
    return ite::BridgeRobot::open(o.robot_cmd, bo);
  }
  if (o.robot_mode == "dds") {
#ifdef SAFEITE_HAVE_DDS
    dds::DdsRobotOptions d;
    d.domain = o.dds_domain;
    d.safety_count = thresholds.size();
    d.timeout_s = o.timeout;
    d.connect_timeout_s = o.connect_timeout;
    d.damage = o.damage;
    robot_json["domain"] = o.dds_domain;
    robot_json["timeout_s"] = o.timeout;
    robot_json["topics"] = {dds::dds_topic_name(dds::kRequestTopic), dds::dds_topic_name(dds::kResultTopic)};
    return std::make_unique<dds::DdsRobot>(d);
#else
    throw InvalidArgument("--robot-mode dds: this safe-ite was built without DDS (SAFEITE_WITH_DDS=OFF)");
#endif
  }
  if (o.robot_mode == "manual") {
    return std::make_unique<ite::ManualRobot>(o.operator_in ? *o.operator_in : std::cin,
                                              o.operator_out ? *o.operator_out : std::cerr, thresholds.size(),
                                              names);
  }
  throw InvalidArgument("--robot-mode must be sim, bridge, dds or manual, got '" + o.robot_mode + "'");
}

}  // namespace

Adaptation open_adaptation(const AdaptRequest& o) {
  std::vector<std::string> measures;
  const ite::AdaptConfig cfg = resolve_adapt_config(o, measures);
  const ite::RevalidationPlan plan = resolve_revalidation_plan(o);
  Adaptation a;
  a.map = load_map_for_adaptation(o.map);
  ite::MapPrior prior = make_map_prior(a.map, measures, cfg.thresholds);
  // The other maps take this map's measures and thresholds: the thresholds judge the robot's trials.
  std::vector<ite::MapPrior> more;
  nlohmann::json header_extra = nlohmann::json::object();
  for (const std::string& path : o.extra_maps) {
    MapForAdaptation m = load_map_for_adaptation(path);
    check_same_descriptors(a.map, m);
    more.push_back(make_map_prior(m, prior.safety_names, prior.thresholds));
    header_extra["extra_maps"].push_back({{"path", path}, {"hash", m.hash}});
    a.extra_maps.push_back(std::move(m));
  }
  ite::Adapter adapter = more.empty() ? ite::Adapter(std::move(prior), cfg, o.seed)
                                      : ite::Adapter(std::move(prior), std::move(more), cfg, o.seed);
  nlohmann::json robot_json;
  a.robot = make_robot(o, a, adapter, robot_json);
  a.session = std::make_unique<AdaptationSession>(std::move(adapter), *a.robot, robot_json, o.seed,
                                                  header_extra, plan);
  if (o.log.empty())
    throw InvalidArgument("--log LOG.jsonl is required (with --resume to continue that log)");
  if (o.resume) {
    a.replayed = a.session->resume(o.log);
  } else {
    a.session->create(o.log);
  }
  return a;
}

}  // namespace safeite::pipeline
