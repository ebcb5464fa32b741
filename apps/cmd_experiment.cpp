// `safe-ite experiment`: the paper's comparison end to end (maps, every adaptation run, CSV, report);
// `safe-ite report DIR`: the figures, table and statistics of an experiment folder (scripts/report.py).

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>

#include "clip.hpp"
#include "command.hpp"
#include "python_scripts.hpp"
#include "safeite/core/experiment_layout.hpp"
#include "safeite/core/log.hpp"
#include "safeite/core/mpi_launch.hpp"
#include "safeite/core/progress.hpp"
#include "safeite/pipeline/experiment_plan.hpp"
#include "safeite/pipeline/experiment_results.hpp"
#include "safeite/pipeline/experiment_runner.hpp"
#include "safeite/render/frame_writer.hpp"

namespace {

using namespace safeite;

struct ExperimentOptions {
  std::string config;
  std::string out;
  int threads = 0;
  bool resume = false;
  bool quiet = false;
  bool no_report = false;
  bool json = false;
  bool dry_run = false;
  bool maps_only = false;
  bool videos = false;  // then `safe-ite videos DIR`: the clips the results page links
  app::ClipOptions clip;
};

void run(const ExperimentOptions& o) {
  if (o.videos) render::find_ffmpeg();  // refused now, not after hours of runs
  const pipeline::ExperimentConfig config = pipeline::load_experiment_config(o.config);
  const auto runs = pipeline::plan_runs(config, o.out);
  const bool root = mpi_launch().rank == 0;  // under mpirun only rank 0 talks to the user
  if (!o.quiet && !o.json && root) {
    std::printf(
        "experiment %s: %zu damages x %zu algorithms x %zu maps x %d replicates = %zu runs of %d trials\n",
        o.config.c_str(), config.damages.size(), config.algorithms.size(), config.map_seeds.size(),
        config.replicates, runs.size(), config.trials);
    std::fflush(stdout);
  }
  if (o.dry_run) {
    std::cout << pipeline::to_yaml(config, o.out);
    return;
  }
  pipeline::ExperimentRequest request{o.out, o.threads, o.resume, o.quiet || o.json, o.maps_only};
  const nlohmann::json result = pipeline::run_experiment(config, request);
  if (result.contains("mpi_worker")) return;  // a worker rank under mpirun: rank 0 reports
  if (o.maps_only) {
    if (o.json) std::cout << result.dump(2) << "\n";
    if (!o.quiet && !o.json) {
      std::printf("maps: %zu ready in %s under %s (runs: rerun with --resume)\n", result["maps"].size(),
                  format_duration(result["map_time_s"].get<double>()).c_str(), o.out.c_str());
    }
    return;
  }
  if (o.json) {
    std::cout << result.dump(2) << "\n";
  } else if (!o.quiet) {
    const auto revalidated = result["runs_revalidated"].get<std::size_t>();
    const std::string revalidated_text =
        revalidated > 0 ? ", " + std::to_string(revalidated) + " only re-validated" : "";
    std::printf("maps: %s; adaptation: %zu runs (%zu skipped, %zu resumed%s) in %s on %d threads\n",
                format_duration(result["map_time_s"].get<double>()).c_str(),
                result["runs"].get<std::size_t>(), result["runs_skipped"].get<std::size_t>(),
                result["runs_resumed"].get<std::size_t>(), revalidated_text.c_str(),
                format_duration(result["adaptation_time_s"].get<double>()).c_str(),
                result["threads"].get<int>());
    if (result.contains("mpi_ranks")) {
      std::printf("MPI: %d ranks (rank 0 built the maps on %d threads and handed out the runs)\n",
                  result["mpi_ranks"].get<int>(), result["threads"].get<int>());
    }
    const ExperimentLayout layout(o.out);
    std::printf("results: %s, %s\n", layout.runs_csv().c_str(), layout.curves_csv().c_str());
    std::fflush(stdout);
  }
  if (!o.no_report) pipeline::run_report(app::python_scripts(), o.out, o.quiet || o.json);
  if (o.videos) app::write_experiment_clips(o.out, "gif", o.clip);
}

void setup_experiment(CLI::App& app) {
  auto o = std::make_shared<ExperimentOptions>();
  CLI::App* cmd = app.add_subcommand(
      "experiment",
      "Run the paper's comparison end to end: build (or reuse) the maps, run every damage x algorithm x map "
      "x\n"
      "replicate adaptation in parallel (each run's trial log kept under DIR/logs), write DIR/runs.csv and\n"
      "DIR/curves.csv, then the report (figures, table, paired Wilcoxon tests). docs/experiment.md.\n"
      "With `gaps:` in the config, every damage also runs once per reality-gap profile "
      "(docs/reality-gap.md).");
  cmd->add_option("--config", o->config,
                  "Experiment preset: a YAML file, or a built-in name (" +
                      safeite::app::builtin_list("experiments") + ")")
      ->required()
      ->transform(safeite::app::builtin_or_file("experiments"))
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "Output folder (refused if it exists and is not empty, unless --resume)")
      ->required();
  cmd->add_option("--threads", o->threads, "Worker threads for map building and for the runs (0: every core)")
      ->transform(app::in_range<int>(limits::threads()))
      ->capture_default_str();
  cmd->add_flag("--resume", o->resume, "Continue DIR: finished runs are skipped, interrupted ones resumed");
  cmd->add_flag("--no-report", o->no_report, "Only the CSV files, not the report");
  cmd->add_flag("--maps-only", o->maps_only,
                "Build (or resume) the maps, then stop: no runs and no report (then rerun with --resume)");
  cmd->add_flag("--json", o->json, "Print the experiment's summary as JSON (no progress line, quiet report)");
  cmd->add_flag("--quiet", o->quiet, "No progress line and no table");
  cmd->add_flag(
      "--videos", o->videos,
      "At the end, render per damage sIT&E's best safe and IT&E's best gait (as `safe-ite videos DIR`)");
  app::add_clip_options(*cmd, o->clip, "video-");
  cmd->add_flag("--dry-run", o->dry_run,
                "Validate the config, print the plan and the resolved config; write nothing");
  cmd->callback([o] { run(*o); });
}

struct ReportOptions {
  std::string dir;
  bool quiet = false;
  bool videos = false;
  app::ClipOptions clip;
};

void setup_report(CLI::App& app) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "report",
      "Figures, table and statistics of an experiment folder: fig_comparison.png (the paper's Fig. 2),\n"
      "fig_curves.png, summary.md and summary.json (scripts/report.py, run with /usr/bin/python3 or\n"
      "$SAFEITE_PYTHON).");
  cmd->add_option("dir", o->dir, "The --out folder of `safe-ite experiment` (holds runs.csv)")->required();
  cmd->add_flag("--quiet", o->quiet, "Do not print the table");
  cmd->add_flag("--videos", o->videos,
                "Also render per damage sIT&E's best safe and IT&E's best gait (as `safe-ite videos DIR`)");
  app::add_clip_options(*cmd, o->clip, "video-");
  cmd->callback([o] {
    pipeline::run_report(app::python_scripts(), o->dir, o->quiet);
    if (o->videos) app::write_experiment_clips(o->dir, "gif", o->clip);
  });
}

}  // namespace

SAFEITE_REGISTER_COMMAND("", 40, setup_experiment);
SAFEITE_REGISTER_COMMAND("", 41, setup_report);
