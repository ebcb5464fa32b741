#include "safeite/pipeline/serve_robot.hpp"

#include "safeite/core/error.hpp"
#include "safeite/core/format.hpp"
#include "safeite/pipeline/adaptation.hpp"
#include "safeite/pipeline/map_for_adaptation.hpp"
#ifdef SAFEITE_HAVE_DDS
#include "safeite/dds/names.hpp"
#include "safeite/dds/serve.hpp"
#endif

namespace safeite::pipeline {

ServeRobotReport serve_robot(const ServeRobotRequest& r, std::ostream& out, const std::atomic<bool>& stop) {
#ifdef SAFEITE_HAVE_DDS
  const MapForAdaptation map = load_map_for_adaptation(r.map);
  const ite::MapPrior prior = make_map_prior(map, {}, r.thresholds);
  AdaptRequest sim;
  sim.damage = r.damage;
  sim.gap = r.gap;
  sim.robot_config = r.robot_config;
  sim.noise = r.noise;
  sim.seed = r.seed;
  std::unique_ptr<sim::RobotModel> model;
  nlohmann::json robot_json;
  const std::unique_ptr<ite::Robot> robot =
      make_sim_robot(sim, map, prior.safety_names, prior.thresholds, model, robot_json);
  dds::ServeOptions options;
  options.domain = r.domain;
  options.one_session = r.one_session;
  options.max_requests = r.max_requests;
  if (!r.quiet) {
    options.on_answer = [&out](const dds::RequestMessage& m, const dds::ResultMessage& res) {
      out << "serve-robot: "
          << (m.revalidation == 0 ? "trial " + std::to_string(m.trial)
                                  : "re-run " + std::to_string(m.revalidation) + " of trial " +
                                        std::to_string(m.trial) + "'s gait")
          << " (cell " << m.cell << "): ";
      if (res.ok) {
        out << format_fixed(res.speed, 3) << " m/s, safety";
        for (double v : res.safety) out << " " << format_fixed(v, 2);
      } else {
        out << "not run: " << res.message;
      }
      out << std::endl;
    };
    out << "serve-robot: " << robot->name() << " on DDS domain " << r.domain << ", answering "
        << dds::dds_topic_name(dds::kRequestTopic) << " on " << dds::dds_topic_name(dds::kResultTopic)
        << (r.one_session ? " for one session" : " until interrupted") << std::endl;
  }
  const dds::ServeReport report = dds::serve(*robot, options, stop);
  return {report.requests, report.runs};
#else
  (void)r;
  (void)out;
  (void)stop;
  throw InvalidArgument("serve-robot --dds: this safe-ite was built without DDS (SAFEITE_WITH_DDS=OFF)");
#endif
}

}  // namespace safeite::pipeline
