#pragma once
// The ask / evaluate / tell loop of MAP-Elites up to an evaluation budget, with progress,
// checkpoint and cancellation callbacks. The loop only stops at batch boundaries, so a run that is
// checkpointed, killed and resumed continues exactly as the uninterrupted run would have.

#include <cstdint>
#include <functional>

#include "safeite/qd/archive.hpp"
#include "safeite/qd/evaluator.hpp"
#include "safeite/qd/map_elites.hpp"

namespace safeite::qd {

struct RunProgress {
  std::uint64_t evaluations = 0;          // total, including evaluations before a resume
  std::uint64_t invalid_evaluations = 0;  // total
  std::uint64_t evaluations_this_run = 0;
  std::uint64_t max_evaluations = 0;
  double elapsed_s = 0.0;    // wall time of this run_map_elites call
  double evals_per_s = 0.0;  // evaluations_this_run / elapsed_s
  TellSummary last;          // what the last batch did
};

struct RunOptions {
  // Total budget counted from evaluation 0 (a resumed run counts what it already did). A batch
  // is only started if it fits entirely: the run ends at the last whole batch <= the budget.
  std::uint64_t max_evaluations = 0;
  // Call on_checkpoint each time the evaluation count crosses a multiple of this (0 = never),
  // at a batch boundary.
  std::uint64_t checkpoint_every = 0;
  // Also call on_checkpoint once at the end (budget reached, or stopped), if anything ran.
  bool checkpoint_at_end = true;
  std::function<void(const MapElites&)> on_checkpoint;
  // After every batch.
  std::function<void(const MapElites&, const RunProgress&)> on_batch;
  // Polled before every batch; true ends the run cleanly (e.g. set by a SIGINT handler).
  std::function<bool()> should_stop;
};

struct RunSummary {
  std::uint64_t evaluations = 0;  // total
  std::uint64_t invalid_evaluations = 0;
  std::uint64_t evaluations_this_run = 0;
  std::uint64_t batches_this_run = 0;
  double elapsed_s = 0.0;
  bool stopped = false;  // should_stop() ended the run before the budget
  ArchiveStats stats;
};

// Throws InvalidArgument if max_evaluations is 0; errors of the evaluator and callbacks propagate
// (the MAP-Elites object is then left with the failed batch pending).
RunSummary run_map_elites(MapElites& map_elites, BatchEvaluator& evaluator, const RunOptions& options);

}  // namespace safeite::qd
