// `safe-ite experiment`: the paper's comparison end to end (maps, every adaptation run, CSV, report);
// `safe-ite report DIR`: the figures, table and statistics of an experiment folder (scripts/report.py).

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <vector>

#include "clip.hpp"
#include "command.hpp"
#include "python_scripts.hpp"
#include "safeite/core/error.hpp"
#include "safeite/core/experiment_layout.hpp"
#include "safeite/core/log.hpp"
#include "safeite/core/mpi_launch.hpp"
#include "safeite/core/progress.hpp"
#include "safeite/pipeline/experiment_plan.hpp"
#include "safeite/pipeline/experiment_results.hpp"
#include "safeite/pipeline/experiment_runner.hpp"
#include "safeite/pipeline/experiment_shards.hpp"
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
  std::string shard;    // "I/N": only shard I of N (pipeline/experiment_shards.hpp)
  app::ClipOptions clip;
};

struct MergeOptions {
  std::vector<std::string> dirs;  // DIR, then folders of shards run elsewhere
  bool no_report = false;
  bool quiet = false;
  bool json = false;
};

void merge(const MergeOptions& o) {
  const std::vector<std::string> more(o.dirs.begin() + 1, o.dirs.end());
  const nlohmann::json timing = pipeline::merge_experiment(o.dirs.front(), more);
  if (o.json) {
    std::cout << timing.dump(2) << "\n";
  } else if (!o.quiet) {
    const ExperimentLayout layout(o.dirs.front());
    std::printf("merged %zu shards: %zu runs (%s of adaptation summed over the shards)\nresults: %s, %s\n",
                timing["shards"].size(), timing["runs"].get<std::size_t>(),
                format_duration(timing["adaptation_time_s"].get<double>()).c_str(), layout.runs_csv().c_str(),
                layout.curves_csv().c_str());
    std::fflush(stdout);
  }
  if (!o.no_report) pipeline::run_report(app::python_scripts(), o.dirs.front(), o.quiet || o.json);
}

void print_shard_done(const ExperimentOptions& o, const pipeline::Shard& shard,
                      const nlohmann::json& result) {
  std::printf(
      "shard %d/%d: %zu runs (%zu skipped, %zu resumed) in %s on %d threads\nshard record: %s\n"
      "when every shard is done: safe-ite experiment merge %s\n",
      shard.index, shard.count, result["runs"].get<std::size_t>(), result["runs_skipped"].get<std::size_t>(),
      result["runs_resumed"].get<std::size_t>(),
      format_duration(result["adaptation_time_s"].get<double>()).c_str(), result["threads"].get<int>(),
      ExperimentLayout(o.out).shard_record(shard.index, shard.count).c_str(), o.out.c_str());
  std::fflush(stdout);
}

void run(const ExperimentOptions& o) {
  if (o.videos) render::find_ffmpeg();  // refused now, not after hours of runs
  const pipeline::Shard shard = o.shard.empty() ? pipeline::Shard{} : pipeline::parse_shard(o.shard);
  if (shard.active() && o.videos)
    throw InvalidArgument("--videos: not with --shard (run `safe-ite videos` after the merge)");
  const pipeline::ExperimentConfig config = pipeline::load_experiment_config(o.config);
  const auto runs = pipeline::select_shard(pipeline::plan_runs(config, o.out), shard);
  const bool root = mpi_launch().rank == 0;  // under mpirun only rank 0 talks to the user
  if (!o.quiet && !o.json && root) {
    std::printf(
        "experiment %s: %s%zu damages x %zu algorithms x %zu maps x %d replicates = %zu runs of %d "
        "trials%s\n",
        o.config.c_str(),
        config.gaps.empty() ? "" : (std::to_string(config.gaps.size()) + " gaps x ").c_str(),
        config.damages.size(), config.algorithms.size(), config.map_seeds.size(), config.replicates,
        pipeline::plan_runs(config, o.out).size(), config.trials,
        shard.active() ? (", shard " + o.shard + ": " + std::to_string(runs.size()) + " of them").c_str()
                       : "");
    std::fflush(stdout);
  }
  if (o.dry_run) {
    std::cout << pipeline::to_yaml(config, o.out);
    return;
  }
  pipeline::ExperimentRequest request{o.out, o.threads, o.resume, o.quiet || o.json, o.maps_only, shard};
  const nlohmann::json result = pipeline::run_experiment(config, request);
  if (result.contains("mpi_worker")) return;  // a worker rank under mpirun: rank 0 reports
  if (shard.active() && !o.maps_only) {       // no runs.csv yet: the merge writes it and the report
    if (o.json) std::cout << result.dump(2) << "\n";
    if (!o.quiet && !o.json) print_shard_done(o, shard, result);
    return;
  }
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
  // Not ->required(): `experiment merge DIR...` has neither (checked in the callback instead).
  cmd->add_option("--config", o->config,
                  "Experiment preset: a YAML file, or a built-in name (" +
                      safeite::app::builtin_list("experiments") + "); required")
      ->transform(safeite::app::builtin_or_file("experiments"))
      ->check(CLI::ExistingFile);
  cmd->add_option(
      "--out", o->out,
      "Output folder (refused if it exists and is not empty, unless --resume or --shard); required");
  cmd->add_option(
      "--shard", o->shard,
      "I/N: run only shard I of N (every N-th run, from the I-th; e.g. a Slurm job array). The maps "
      "must be built (--maps-only); shards share --out, each writes DIR/shards/shard-I-of-N.json, "
      "a rerun continues it; then `experiment merge DIR` (docs/cluster.md)");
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
  auto m = std::make_shared<MergeOptions>();
  CLI::App* merge_cmd = cmd->add_subcommand(
      "merge",
      "Merge a sharded experiment (`experiment --shard I/N`): check that every shard finished, then write\n"
      "DIR/runs.csv, curves.csv and timing.json from every run's log, then the report. Folders after DIR "
      "hold\n"
      "shards run elsewhere: their logs and shard records are copied into DIR first (the same experiment,\n"
      "checked). Missing, foreign or conflicting shards are refused, and nothing is written "
      "(docs/cluster.md).");
  merge_cmd->add_option("dirs", m->dirs, "DIR (the experiment folder), then more shard folders")
      ->required()
      ->check(CLI::ExistingDirectory);
  merge_cmd->add_flag("--no-report", m->no_report, "Only the CSV files, not the report");
  merge_cmd->add_flag("--json", m->json, "Print the merged timing.json (quiet report)");
  merge_cmd->add_flag("--quiet", m->quiet, "No table");
  merge_cmd->callback([m] { merge(*m); });
  cmd->callback([o, merge_cmd] {
    if (merge_cmd->parsed()) return;
    if (o->config.empty()) throw CLI::RequiredError("--config");
    if (o->out.empty()) throw CLI::RequiredError("--out");
    run(*o);
  });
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
