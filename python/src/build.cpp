// safeite.build_map: `safe-ite map build` from Python. Runs without the GIL; at every batch
// boundary it takes the GIL to call `progress` and to check for Ctrl-C (PyErr_CheckSignals). A
// KeyboardInterrupt (or an exception from `progress`) stops the build after its final checkpoint
// and is raised then, so that the map can be continued with resume=True.

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "from_apps.hpp"
#include "safeite/core/data_dir.hpp"
#include "safeite/core/error.hpp"
#include "safeite/core/range.hpp"

namespace safeite::python {

namespace {

py::dict progress_dict(const qd::RunProgress& p, const qd::ArchiveStats& s) {
  py::dict d;
  d["evaluations"] = p.evaluations;
  d["max_evaluations"] = p.max_evaluations;
  d["invalid_evaluations"] = p.invalid_evaluations;
  d["evaluations_this_run"] = p.evaluations_this_run;
  d["elapsed_s"] = p.elapsed_s;
  d["evals_per_s"] = p.evals_per_s;
  d["filled_cells"] = s.filled_cells;
  d["cells"] = s.num_cells;
  d["coverage"] = s.coverage;
  d["qd_score"] = s.qd_score;
  d["best_speed"] = s.filled_cells ? py::object(py::float_(s.best_objective)) : py::object(py::none());
  return d;
}

py::object build(const std::string& config, const std::string& out, std::optional<std::uint64_t> evals,
                 std::optional<int> threads, const py::object& progress, std::optional<std::uint64_t> seed,
                 std::optional<std::uint64_t> checkpoint_every, bool resume, bool overwrite,
                 std::optional<std::string> gap) {
  if (resume && overwrite) throw InvalidArgument("resume and overwrite exclude each other");
  // the ranges of `safe-ite map build`'s flags
  if (threads) check_range("threads", *threads, limits::threads());
  if (evals) check_range("evals", static_cast<double>(*evals), limits::evaluations());
  if (checkpoint_every)
    check_range("checkpoint_every", static_cast<double>(*checkpoint_every), limits::evaluations());
  if (!progress.is_none() && !PyCallable_Check(progress.ptr()))
    throw py::type_error("progress: expected a callable or None");
  BuildRequest r;
  r.config = data::resolve(config, "configs", "config");
  r.out = out;
  r.evals = evals;
  r.threads = threads;
  r.seed = seed;
  r.checkpoint_every = checkpoint_every;
  r.gap = gap;
  r.resume = resume;
  r.overwrite = overwrite;
  // A Python exception raised in a callback (KeyboardInterrupt from the signal handler, or one of
  // `progress`'s) ends the run at the batch boundary and is re-raised after the final checkpoint.
  std::optional<py::error_already_set> pending;
  r.should_stop = [&]() {
    if (pending) return true;
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) pending.emplace();
    return pending.has_value();
  };
  r.on_progress = [&](const qd::RunProgress& p, const qd::ArchiveStats& s) {
    if (progress.is_none() || pending) return;
    py::gil_scoped_acquire gil;
    try {
      progress(progress_dict(p, s));
    } catch (py::error_already_set& e) {
      pending.emplace(std::move(e));
    }
  };
  nlohmann::json summary;
  {
    py::gil_scoped_release release;
    summary = build_map(r);
  }
  if (pending) {
    py::error_already_set e = std::move(*pending);
    pending.reset();
    throw e;
  }
  return from_json(summary);
}

}  // namespace

void bind_build(py::module_& m) {
  m.def("build_map", &build, py::arg("config"), py::arg("out"), py::arg("evals") = py::none(),
        py::arg("threads") = py::none(), py::arg("progress") = py::none(), py::arg("seed") = py::none(),
        py::arg("checkpoint_every") = py::none(), py::arg("resume") = false, py::arg("overwrite") = false,
        py::arg("gap") = py::none(),
        R"(Builds a map as `safe-ite map build` does: config is a map YAML file or a built-in name
(map_icub_crawler); out is the map, also the checkpoint (with <stem>.config.yaml and
<stem>.stats.jsonl). evals, threads, seed and checkpoint_every override the config's (threads 0:
every core); gap builds on the robot across a reality-gap profile at its mean ('gap-medium', a
file, or 'nominal'; `map build --gap`). progress(dict) is called after every batch. Ctrl-C stops at the next batch boundary,
writes the final checkpoint and raises KeyboardInterrupt (continue with resume=True). Returns
the summary of `safe-ite map build --json`.)");
}

}  // namespace safeite::python
