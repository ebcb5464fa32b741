// safeite.Adapter: the ask/tell adaptation loop of `safe-ite adapt` over a Map, for a robot that
// Python drives (a function, a real robot's driver, or safeite.SimulatedRobot). log_to() and
// resume() write and continue the CLI's durable trial log: the same header (map hash, algorithm,
// resolved config, seed, re-validation plan), one fsynced line per trial, the summary line when the
// run is done, then one line per re-run of revalidate().

#include "safeite/ite/adapter.hpp"

#include <pybind11/stl.h>

#include <chrono>
#include <mutex>
#include <optional>

#include "bindings.hpp"
#include "from_apps.hpp"
#include "map_py.hpp"
#include "safeite/core/config.hpp"
#include "safeite/core/error.hpp"
#include "safeite/ite/adapt_config.hpp"
#include "safeite/ite/algorithm_registry.hpp"
#include "safeite/ite/revalidation.hpp"
#include "safeite/ite/summary.hpp"
#include "safeite/ite/trial_log.hpp"

namespace safeite::python {

namespace {

struct PyAdapter {
  std::shared_ptr<PyMap> map;
  std::vector<std::shared_ptr<PyMap>> extra_maps;  // site-multi's other maps
  ite::AdaptConfig config;
  std::uint64_t seed = 0;
  std::vector<std::string> safety_names;
  std::vector<double> thresholds;
  std::unique_ptr<ite::Adapter> adapter;
  ite::RevalidationPlan plan;            // revalidate()'s re-runs, recorded in the log header
  std::vector<ite::RerunRecord> reruns;  // this run's re-runs so far (a resumed log's first)
  bool summary_logged = false;           // the log has the trials' summary line
  std::optional<ite::TrialLogWriter> log;
  double native_seconds = 0;  // inside ite::Adapter::ask/tell (the Python-overhead benchmark's reference)
  // Start of this session's run (creation, or resume), for the summary's wall_time_s as the CLI writes it.
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();

  // The header `safe-ite adapt` writes (cmd_adapt.cpp), with `robot` as its "robot" entry.
  ite::LogHeader header(const py::object& robot, const std::string& robot_name) const {
    nlohmann::json robot_json =
        robot.is_none() ? nlohmann::json{{"mode", "python"}} : to_json(robot, "robot");
    const nlohmann::json config_json = {{"adapt", ite::to_json(config)},
                                        {"safety_measures", safety_names},
                                        {"thresholds", thresholds},
                                        {"robot", robot_json}};
    ite::LogHeader h = ite::make_header(map->map.hash, config.algorithm, config_json, seed);
    h.robot = robot_name;
    h.revalidation = plan;
    for (const auto& m : extra_maps)
      h.extra["extra_maps"].push_back({{"path", m->map.path}, {"hash", m->map.hash}});
    return h;
  }
  // The summary line once the run is done; once the re-runs are logged too (or none is due) the log
  // is complete, so its lock is released.
  void finish_log() {
    if (!log || !adapter->done()) return;
    if (!summary_logged) {  // a log started after the run: its re-runs so far follow the summary
      nlohmann::json summary = ite::to_json(adapter->summary());
      summary["wall_time_s"] =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      log->append_summary(summary);
      summary_logged = true;
      for (const auto& r : reruns) log->append_rerun(r);
    }
    const bool gait = ite::recommended_gait(adapter->trials()).has_value();
    if (!gait || static_cast<int>(reruns.size()) >= plan.total()) log->close();
  }
};

// `revalidation=`: {"noisy": N, "noise_free": M} or None (no re-runs).
ite::RevalidationPlan plan_arg(const py::object& revalidation) {
  if (revalidation.is_none()) return ite::RevalidationPlan::off();
  if (!py::isinstance<py::dict>(revalidation)) {
    throw py::type_error("revalidation: expected a dict {'noisy': N, 'noise_free': M} or None");
  }
  const nlohmann::json j = to_json(revalidation, "revalidation");
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (it.key() != "noisy" && it.key() != "noise_free") {
      throw InvalidArgument("revalidation: unknown key '" + it.key() + "' (expected noisy, noise_free)");
    }
  }
  nlohmann::json full = {{"noisy", 0}, {"noise_free", 0}};
  full.update(j);
  return ite::revalidation_plan_from_json(full);
}

ite::AdaptConfig parse_config(const py::object& config, const std::optional<std::string>& algorithm,
                              const std::optional<int>& trials, std::vector<std::string>* measures) {
  ite::AdaptConfig cfg;
  if (!config.is_none()) {
    if (!py::isinstance<py::dict>(config))
      throw py::type_error("config: expected a dict (the `adapt:` mapping of docs/adaptation.md)");
    nlohmann::json j = to_json(config, "config");
    if (j.contains("safety_measures")) {  // accepted here too, as in an adapt --config file
      *measures = j["safety_measures"].get<std::vector<std::string>>();
      j.erase("safety_measures");
    }
    cfg = ite::parse_adapt_config(config::Node::parse(j.dump(), "config"));
  }
  if (algorithm) cfg.algorithm = ite::parse_algorithm(*algorithm);
  if (trials) {
    check_range("trials", *trials, ite::adapt_field("stopping.max_trials").range);
    cfg.stopping.max_trials = *trials;
  }
  cfg.validate();
  return cfg;
}

py::dict observation_dict(const ite::Observation& o) {
  py::dict d;
  d["speed"] = o.speed;
  d["safety"] = o.safety;
  d["ok"] = o.ok;
  d["message"] = o.message;
  d["wall_time"] = o.wall_time;
  return d;
}

// safeite.Rerun: what Adapter.revalidate hands the robot for each re-run.
void bind_rerun(py::module_& m) {
  using R = ite::RerunRequest;
  py::class_<R>(m, "Rerun",
                "A re-run of the recommended gait (Adapter.revalidate): not a trial, no model changes.")
      .def_readonly("rerun", &R::rerun, "Number of the re-run (1, 2, ...; the noisy ones first).")
      .def_readonly("reruns", &R::reruns, "How many re-runs the plan has.")
      .def_readonly("noise", &R::noise, "False: a noise-free re-run (a simulated robot without its noise).")
      .def_property_readonly(
          "trial", [](const R& r) { return r.gait.trial; }, "The trial whose gait is re-run.")
      .def_property_readonly(
          "cell", [](const R& r) { return r.gait.cell; }, "Its cell.")
      .def_property_readonly(
          "params", [](const R& r) { return to_numpy(r.gait.params); }, "Controller parameters to run.")
      .def_property_readonly(
          "descriptor", [](const R& r) { return to_numpy(r.gait.descriptor); },
          "The cell's elite's descriptor.")
      .def("__repr__", [](const R& r) {
        return "Rerun(rerun=" + std::to_string(r.rerun) + ", noise=" + (r.noise ? "True" : "False") +
               ", trial=" + std::to_string(r.gait.trial) + ")";
      });
}

void bind_records(py::module_& m) {
  py::class_<ite::ModelPrediction>(m, "Prediction",
                                   "A model's prediction at a cell: mean and standard deviation (sigma).")
      .def_readonly("mean", &ite::ModelPrediction::mean)
      .def_readonly("sigma", &ite::ModelPrediction::sigma)
      .def("__repr__", [](const ite::ModelPrediction& p) {
        return "Prediction(mean=" + std::to_string(p.mean) + ", sigma=" + std::to_string(p.sigma) + ")";
      });
  using P = ite::Proposal;
  py::class_<P>(m, "Proposal",
                "The next trial: a map cell, its controller and the models' predictions there.")
      .def_readonly("trial", &P::trial, "Number of the trial (1, 2, ...).")
      .def_readonly("candidate", &P::candidate, "Row of the cell in the Map's arrays.")
      .def_readonly("cell", &P::cell, "Archive cell index.")
      .def_property_readonly(
          "params", [](const P& p) { return to_numpy(p.params); }, "Controller parameters to run.")
      .def_property_readonly(
          "descriptor", [](const P& p) { return to_numpy(p.descriptor); }, "The cell's elite's descriptor.")
      .def_readonly("predictions", &P::predictions,
                    "Predictions by model ('speed' in m/s, each safety measure in its unit).")
      .def_readonly("acquisition", &P::acquisition, "Acquisition score (log ECI for site / site-delta).")
      .def_readonly("p_feasible", &P::p_feasible, "Model probability that every constraint holds.")
      .def_readonly("feasibility_only", &P::feasibility_only,
                    "site: no safe observation yet, the score was P(safe).")
      .def_readonly("threshold_fallback", &P::threshold_fallback,
                    "site-delta: no cell reached 1 - delta; the safest was chosen.")
      .def_property_readonly(
          "extra", [](const P& p) { return from_json(p.extra); },
          "The algorithm's own numbers about this choice (site-budget: risk_cap; safeopt: safe_set, ...).")
      .def("__repr__", [](const P& p) {
        return "Proposal(trial=" + std::to_string(p.trial) + ", cell=" + std::to_string(p.cell) + ")";
      });
  using T = ite::TrialRecord;
  py::class_<T>(m, "TrialRecord", "One trial as the trial log records it.")
      .def_readonly("trial", &T::trial)
      .def_readonly("cell", &T::cell)
      .def_readonly("params", &T::params)
      .def_readonly("descriptor", &T::descriptor)
      .def_readonly("predictions", &T::predictions)
      .def_readonly("acquisition", &T::acquisition)
      .def_readonly("ok", &T::ok, "False: the robot could not run the trial.")
      .def_readonly("speed", &T::speed, "Observed speed (m/s).")
      .def_readonly("safety", &T::safety, "Observed safety values, one per measure.")
      .def_readonly("safe", &T::safe, "Every safety value within its threshold (False when not ok).")
      .def_readonly("message", &T::message)
      .def_readonly("wall_time", &T::wall_time)
      .def_property_readonly(
          "extra", [](const T& t) { return from_json(t.extra); },
          "Algorithm-specific numbers (p_feasible, ...).")
      .def_property_readonly(
          "fields", [](const T& t) { return from_json(t.fields); },
          "Top-level entries the algorithm adds to the log line (site-budget: risk_budget).")
      .def(
          "to_dict", [](const T& t) { return from_json(ite::to_json(t)); },
          "The record as its trial-log line.")
      .def("__repr__", [](const T& t) {
        return "TrialRecord(trial=" + std::to_string(t.trial) + ", cell=" + std::to_string(t.cell) +
               ", speed=" + std::to_string(t.speed) + ", safe=" + (t.safe ? "True" : "False") + ")";
      });
  bind_rerun(m);
  py::class_<ite::BestTrial>(m, "BestTrial", "The best safe trial of a run.")
      .def_readonly("trial", &ite::BestTrial::trial)
      .def_readonly("cell", &ite::BestTrial::cell)
      .def_readonly("speed", &ite::BestTrial::speed, "m/s")
      .def("__repr__", [](const ite::BestTrial& b) {
        return "BestTrial(trial=" + std::to_string(b.trial) + ", cell=" + std::to_string(b.cell) +
               ", speed=" + std::to_string(b.speed) + ")";
      });
}

PyAdapter make_adapter(std::shared_ptr<PyMap> map, const std::optional<std::string>& algorithm,
                       const py::object& config, std::uint64_t seed, const std::optional<int>& trials,
                       const std::optional<std::vector<std::string>>& safety_measures,
                       const py::object& revalidation,
                       const std::optional<std::vector<std::shared_ptr<PyMap>>>& extra_maps) {
  PyAdapter a;
  a.plan = plan_arg(revalidation);
  std::vector<std::string> measures;
  a.config = parse_config(config, algorithm, trials, &measures);
  if (safety_measures) measures = *safety_measures;
  ite::MapPrior prior = map_prior(map->map, measures, a.config.thresholds);
  a.thresholds = prior.thresholds;
  a.safety_names = prior.safety_names;
  // The other maps take this map's measures and thresholds, as `safe-ite adapt --extra-map` does.
  std::vector<ite::MapPrior> more;
  for (const auto& m : extra_maps.value_or(std::vector<std::shared_ptr<PyMap>>{})) {
    if (!m) throw InvalidArgument("extra_maps: expected safeite.Map objects, got None");
    python::check_same_descriptors(map->map, m->map);
    more.push_back(map_prior(m->map, prior.safety_names, prior.thresholds));
    a.extra_maps.push_back(m);
  }
  a.adapter = more.empty()
                  ? std::make_unique<ite::Adapter>(std::move(prior), a.config, seed)
                  : std::make_unique<ite::Adapter>(std::move(prior), std::move(more), a.config, seed);
  a.map = std::move(map);
  a.seed = seed;
  return a;
}

// tell()'s arguments as an Observation (the checks of tell).
ite::Observation observation_arg(const PyAdapter& a, const py::object& speed, const py::object& safety,
                                 bool ok, const std::string& message, double wall_time) {
  ite::Observation o;
  o.ok = ok;
  o.message = message;
  if (!std::isfinite(wall_time) || wall_time < 0)
    throw InvalidArgument("wall_time: expected a finite time >= 0 s");
  o.wall_time = wall_time;
  if (ok) {
    if (speed.is_none()) throw InvalidArgument("speed: required when ok=True");
    if (safety.is_none()) throw InvalidArgument("safety: required when ok=True");
    o.speed = number_arg(speed, "speed");
    const auto n = static_cast<std::ptrdiff_t>(a.thresholds.size());
    if (n == 1 && (py::isinstance<py::float_>(safety) || py::isinstance<py::int_>(safety))) {
      o.safety = {number_arg(safety, "safety")};
    } else {
      o.safety = vector_arg(safety, "safety", n);
    }
  }
  return o;
}

ite::TrialRecord tell(PyAdapter& a, const py::object& speed, const py::object& safety, bool ok,
                      const std::string& message, double wall_time) {
  const ite::Observation o = observation_arg(a, speed, safety, ok, message, wall_time);
  const auto t0 = std::chrono::steady_clock::now();
  ite::TrialRecord r = a.adapter->tell(o);
  a.native_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (a.log) {
    a.log->append_trial(r);
    a.finish_log();
  }
  return r;
}

// A Python robot for revalidate(): robot(rerun) returns tell()'s arguments as a dict.
class CallableRobot : public ite::Robot {
 public:
  CallableRobot(const PyAdapter& a, py::object robot) : a_(a), robot_(std::move(robot)) {}
  ite::Observation execute(const ite::TrialRequest&) override {
    throw StateError("revalidate: the robot is asked for re-runs only");
  }
  ite::Observation rerun(const ite::RerunRequest& request) override {
    const py::object outcome = robot_(request);
    if (!py::isinstance<py::dict>(outcome)) {
      throw py::type_error("robot: expected it to return a dict of tell()'s arguments, got " +
                           std::string(py::str(outcome.get_type().attr("__name__"))));
    }
    const py::dict d = outcome.cast<py::dict>();
    for (auto item : d) {
      const std::string key = py::str(item.first);
      if (key != "speed" && key != "safety" && key != "ok" && key != "message" && key != "wall_time") {
        throw py::type_error("robot: unexpected key '" + key + "' (tell()'s arguments only)");
      }
    }
    auto get = [&](const char* key, py::object fallback) {
      return d.contains(key) ? py::reinterpret_borrow<py::object>(d[key]) : fallback;
    };
    return observation_arg(
        a_, get("speed", py::none()), get("safety", py::none()), get("ok", py::bool_(true)).cast<bool>(),
        get("message", py::str("")).cast<std::string>(), get("wall_time", py::float_(0.0)).cast<double>());
  }
  std::string name() const override { return "python"; }

 private:
  const PyAdapter& a_;
  py::object robot_;
};

// The re-runs of the plan not yet done, each logged (fsynced) before the next; returns them as dicts.
py::list revalidate(PyAdapter& a, const py::object& robot) {
  if (!a.adapter->done()) throw StateError("revalidate: the run is not done (re-runs follow the trials)");
  py::list out;
  const auto gait = ite::recommended_gait(a.adapter->trials());
  if (gait) {
    CallableRobot callable(a, robot);
    ite::revalidate(callable, a.plan, *gait, a.thresholds, static_cast<int>(a.reruns.size()),
                    [&](const ite::RerunRecord& r) {
                      if (a.log) a.log->append_rerun(r);
                      a.reruns.push_back(r);
                      out.append(from_json(ite::to_json(r)));
                    });
  }
  if (a.log) a.finish_log();
  return out;
}

}  // namespace

using AdapterClass = py::class_<PyAdapter>;

// The constructor, ask() and tell().
void def_adapter_ask_tell(AdapterClass& cls) {
  cls.def(
         py::init(&make_adapter), py::arg("map"), py::arg("algorithm") = py::none(),
         py::arg("config") = py::none(), py::arg("seed") = 0, py::arg("trials") = py::none(),
         py::arg("safety_measures") = py::none(), py::arg("revalidation") = py::none(),
         py::arg("extra_maps") = py::none(),
         "map: a safeite.Map. algorithm: a name of safeite.algorithms() (default: the config's, else "
         "'site').\n"
         "config: the `adapt:` mapping of docs/adaptation.md as a dict. seed: the run's seed, recorded in\n"
         "the log (the simulated robot's noise seed in the CLI) and drawn from by the algorithms that\n"
         "use random numbers (random-mapsafe, cbo). trials: the budget (config stopping.max_trials).\n"
         "safety_measures: map measures used as constraints (default: the map's threshold measure).\n"
         "revalidation: {'noisy': N, 'noise_free': M}, the re-runs of the best safe trial's gait that\n"
         "revalidate() makes once the run is done (the CLI's sim default is {'noisy': 5, 'noise_free': 1});\n"
         "None: none. Recorded in the log header.\n"
         "extra_maps: more safeite.Map objects for site-multi (same descriptor space; `adapt --extra-map`).")
      .def(
          "ask",
          [](PyAdapter& a) {
            const auto t0 = std::chrono::steady_clock::now();
            ite::Proposal p = a.adapter->ask();
            a.native_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            return p;
          },
          "The next trial (safeite.StateError if one is pending or the run is done).")
      .def("tell", &tell, py::arg("speed") = py::none(), py::arg("safety") = py::none(), py::arg("ok") = true,
           py::arg("message") = "", py::arg("wall_time") = 0.0,
           "The outcome of the pending trial: speed (m/s) and safety (one value per measure), or ok=False if "
           "the\n"
           "robot could not run it. Returns the TrialRecord (also appended to the log, if any).");
}

// What the adapter knows: thresholds, trials, the posterior, whether it is done.
void def_adapter_state(AdapterClass& cls) {
  cls.def_property_readonly(
         "done", [](const PyAdapter& a) { return a.adapter->done(); }, "The run has stopped.")
      .def_property_readonly(
          "stop_reason", [](const PyAdapter& a) { return a.adapter->stop_decision().reason; },
          "Why it stopped (empty while running).")
      .def_property_readonly(
          "best_safe", [](const PyAdapter& a) { return a.adapter->summary().best_safe; },
          "The best safe trial, or None.")
      .def_property_readonly(
          "trials", [](const PyAdapter& a) { return a.adapter->trials(); }, "Every trial record so far.")
      .def_property_readonly(
          "summary", [](const PyAdapter& a) { return from_json(ite::to_json(a.adapter->summary())); },
          "The summary (the log's last line): trials, unsafe_trials, best_safe, ...")
      .def_property_readonly(
          "thresholds", [](const PyAdapter& a) { return a.thresholds; },
          "Safety thresholds, one per measure.")
      .def_property_readonly(
          "safety_names", [](const PyAdapter& a) { return a.safety_names; },
          "Safety measures, in the order of tell()'s safety.")
      .def_property_readonly(
          "algorithm", [](const PyAdapter& a) { return a.config.algorithm; }, "The algorithm's name.")
      .def_property_readonly(
          "config", [](const PyAdapter& a) { return from_json(ite::to_json(a.config)); },
          "The resolved configuration.")
      .def_property_readonly(
          "map", [](const PyAdapter& a) { return a.map; }, "The map adapted from.")
      .def_property_readonly(
          "native_seconds", [](const PyAdapter& a) { return a.native_seconds; },
          "Seconds spent inside the C++ Adapter's ask() and tell() so far (benchmarks).")
      .def_property_readonly(
          "num_candidates", [](const PyAdapter& a) { return a.adapter->candidates().size(); },
          "Candidates the models are over: the map's cells (cbo: its random controllers).");
}

// The re-validation of the recommended gait: revalidate, reruns, revalidation.
void def_adapter_revalidation(AdapterClass& cls) {
  cls.def("revalidate", &revalidate, py::arg("robot"),
          "Once the run is done: re-runs the best safe trial's gait as the plan (revalidation=) says,\n"
          "robot(rerun) returning tell()'s arguments for each safeite.Rerun (a SimulatedRobot draws\n"
          "fresh noise, or none for rerun.noise == False). Re-runs are not trials: no model changes.\n"
          "Each is appended to the log, if any, before the next. Returns the new re-runs as log lines.")
      .def_property_readonly(
          "reruns",
          [](const PyAdapter& a) {
            py::list out;
            for (const auto& r : a.reruns) out.append(from_json(ite::to_json(r)));
            return out;
          },
          "Every re-run so far, as its trial-log line ('type': 'revalidation').")
      .def_property_readonly(
          "revalidation",
          [](const PyAdapter& a) {
            nlohmann::json j = ite::to_json(ite::summarize_revalidation(a.adapter->trials(), a.reruns));
            j["plan"] = ite::to_json(a.plan);
            return from_json(j);
          },
          "What the re-runs say (`safe-ite adapt --json`'s 'revalidation'): speed_m_per_s, safe_share,\n"
          "noise_free_speed_m_per_s, noise_free_safe, recovered, ..., and the plan.");
}

// The trial log: log_to, resume, log_path, close.
void def_adapter_log(AdapterClass& cls) {
  cls.def(
         "log_to",
         [](PyAdapter& a, const std::string& path, const py::object& robot, const std::string& robot_name,
            bool overwrite) {
           if (a.log) throw StateError("log_to: this adapter already logs to " + a.log->path());
           auto writer = ite::TrialLogWriter::create(path, a.header(robot, robot_name), overwrite);
           for (const auto& r : a.adapter->trials()) writer.append_trial(r);
           a.log.emplace(std::move(writer));
           a.summary_logged = false;
           a.finish_log();
         },
         py::arg("path"), py::arg("robot") = py::none(), py::arg("robot_name") = "python",
         py::arg("overwrite") = false,
         "Starts the durable trial log of `safe-ite adapt` (trials so far are written first). robot: the\n"
         "header's robot description (default {'mode': 'python'}; SimulatedRobot.info for a simulated one).")
      .def(
          "resume",
          [](PyAdapter& a, const std::string& path, const py::object& robot, const std::string& robot_name) {
            if (a.log) throw StateError("resume: this adapter already logs to " + a.log->path());
            if (!a.adapter->trials().empty()) throw StateError("resume: the adapter has already run trials");
            auto resumed = ite::TrialLogWriter::resume(path, a.header(robot, robot_name));
            if (!resumed.contents.warning.empty()) {
              PyErr_WarnEx(PyExc_RuntimeWarning, resumed.contents.warning.c_str(), 1);
            }
            for (const auto& record : resumed.contents.trials) a.adapter->replay(record);
            a.summary_logged = resumed.contents.summary.has_value();
            a.reruns = resumed.contents.reruns;
            a.log.emplace(std::move(resumed.writer));
            a.started = std::chrono::steady_clock::now();
            return resumed.contents.trials.size();
          },
          py::arg("path"), py::arg("robot") = py::none(), py::arg("robot_name") = "python",
          "Continues the interrupted run recorded in a trial log (same map, algorithm, config, seed and\n"
          "re-validation): replays its trials into the models and appends to it (a log whose trials are\n"
          "over continues with revalidate()). Returns the number of trials replayed.")
      .def_property_readonly(
          "log_path",
          [](const PyAdapter& a) -> std::optional<std::string> {
            if (!a.log) return std::nullopt;
            return a.log->path();
          },
          "The trial log's path, or None.")
      .def(
          "close",
          [](PyAdapter& a) {
            if (a.log) a.log->close();
            a.log.reset();
          },
          "Closes the log (releases its lock); further trials are not logged.");
}

void bind_adapter(py::module_& m) {
  bind_records(m);
  m.def(
      "algorithms", [] { return from_json(ite::describe_algorithms()); },
      "The adaptation algorithms Adapter accepts, from the registry `safe-ite algorithms` lists: a list of\n"
      "{name, title, description, safety_aware, options: {key: {default, expected, doc, section}}}.");
  AdapterClass cls(m, "Adapter", R"(Adaptation as ask/tell over a map (any of safeite.algorithms()).

ask() proposes the next trial, the caller runs it on its robot, tell() gives the measured speed
and safety and returns the trial's record. The same map, config and observations give the same
trials as `safe-ite adapt`.)");
  def_adapter_ask_tell(cls);
  def_adapter_state(cls);
  def_adapter_revalidation(cls);
  def_adapter_log(cls);
}

// The damaged simulated robot of `safe-ite adapt --robot-mode sim`, as a Python robot callable.
namespace {
struct PySimulatedRobot {
  std::unique_ptr<sim::RobotModel> robot;
  std::unique_ptr<ite::Robot> trials;
  nlohmann::json info;
  std::mutex mutex;  // two Python threads must not share its evaluator (it runs without the GIL)
};
}  // namespace

void bind_simulated_robot(py::module_& m) {
  py::class_<PySimulatedRobot>(
      m, "SimulatedRobot",
      "The damaged simulated robot of `safe-ite adapt --robot-mode sim` for a map: call it with a Proposal.")
      .def(py::init([](const std::shared_ptr<PyMap>& map, const std::string& damage, std::uint64_t seed,
                       bool noise, const std::optional<std::string>& robot,
                       const std::optional<std::vector<std::string>>& safety_measures,
                       const std::optional<std::vector<double>>& thresholds,
                       const std::optional<std::string>& gap) {
             auto s = std::make_unique<PySimulatedRobot>();
             std::string path;
             s->robot = std::make_unique<sim::RobotModel>(robot_for_map(map->map, robot.value_or(""), &path));
             const ite::MapPrior prior =
                 map_prior(map->map, safety_measures.value_or(std::vector<std::string>{}),
                           thresholds.value_or(std::vector<double>{}));
             s->trials =
                 simulated_trial_robot(*s->robot, damage, gap.value_or(""), prior.safety_names,
                                       prior.thresholds, noise, seed, map->map.episode_duration, &s->info);
             s->info["robot"] = path;
             return s;
           }),
           py::arg("map"), py::arg("damage"), py::arg("seed") = 0, py::arg("noise") = true,
           py::arg("robot") = py::none(), py::arg("safety_measures") = py::none(),
           py::arg("thresholds") = py::none(), py::arg("gap") = py::none(),
           "The map's robot (or `robot`) under `damage`, across the reality-gap profile `gap` (name or YAML\n"
           "file) drawn from `seed`, as `safe-ite adapt --gap`; trial t's noise is drawn from mix_seed(seed, "
           "t).\n"
           "`info` records the drawn profile as `gap`.")
      .def(
          "__call__",
          [](PySimulatedRobot& s, const ite::Proposal& p) {
            const ite::TrialRequest request = p.request();
            ite::Observation o;
            {
              py::gil_scoped_release release;
              std::lock_guard<std::mutex> lock(s.mutex);
              o = s.trials->execute(request);
            }
            return observation_dict(o);
          },
          py::arg("proposal"),
          "Runs the trial: a dict with speed, safety, ok, message, wall_time (tell(**result)).")
      .def(
          "__call__",
          [](PySimulatedRobot& s, const ite::RerunRequest& r) {
            ite::Observation o;
            {
              py::gil_scoped_release release;
              std::lock_guard<std::mutex> lock(s.mutex);
              o = s.trials->rerun(r);
            }
            return observation_dict(o);
          },
          py::arg("rerun"),
          "Runs a re-run of Adapter.revalidate: the gait with noise from mix_seed(seed, 2**32 + rerun), or\n"
          "none when rerun.noise is False; the same dict.")
      .def_property_readonly(
          "info", [](const PySimulatedRobot& s) { return from_json(s.info); },
          "The robot entry of the trial-log header `safe-ite adapt --robot-mode sim` writes.")
      .def_property_readonly(
          "name", [](const PySimulatedRobot& s) { return s.trials->name(); }, "The header's robot name.");
}

}  // namespace safeite::python
