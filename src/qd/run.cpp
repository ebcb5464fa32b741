#include "safeite/qd/run.hpp"

#include <chrono>
#include <string>

#include "safeite/core/error.hpp"

namespace safeite::qd {

RunSummary run_map_elites(MapElites& me, BatchEvaluator& evaluator, const RunOptions& options) {
  if (options.max_evaluations == 0) throw InvalidArgument("run_map_elites: max_evaluations must be > 0");
  // Whole batches only: a budget that fits none would finish "successfully" with an empty map.
  if (me.evaluations() == 0 && options.max_evaluations < me.next_batch_size()) {
    throw InvalidArgument("an evaluation budget of " + std::to_string(options.max_evaluations) +
                          " is smaller than the first batch (map_elites.initial_batch = " +
                          std::to_string(me.next_batch_size()) +
                          " random controllers): nothing would be evaluated");
  }
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  RunSummary summary;
  RunProgress progress;
  progress.max_evaluations = options.max_evaluations;
  std::vector<Evaluation> results;
  while (me.evaluations() + me.next_batch_size() <= options.max_evaluations) {
    if (options.should_stop && options.should_stop()) {
      summary.stopped = true;
      break;
    }
    const std::uint64_t before = me.evaluations();
    const auto& batch = me.ask();
    evaluator.evaluate(batch, me.first_eval_index(), results);
    progress.last = me.tell(results);
    summary.evaluations_this_run += me.evaluations() - before;
    ++summary.batches_this_run;
    if (options.on_batch) {
      progress.evaluations = me.evaluations();
      progress.invalid_evaluations = me.invalid_evaluations();
      progress.evaluations_this_run = summary.evaluations_this_run;
      progress.elapsed_s = elapsed();
      progress.evals_per_s = progress.elapsed_s > 0 ? summary.evaluations_this_run / progress.elapsed_s : 0.0;
      options.on_batch(me, progress);
    }
    if (options.checkpoint_every > 0 && options.on_checkpoint &&
        before / options.checkpoint_every != me.evaluations() / options.checkpoint_every) {
      options.on_checkpoint(me);
    }
  }
  if (options.checkpoint_at_end && options.on_checkpoint && summary.batches_this_run > 0)
    options.on_checkpoint(me);
  summary.evaluations = me.evaluations();
  summary.invalid_evaluations = me.invalid_evaluations();
  summary.elapsed_s = elapsed();
  summary.stats = me.archive().stats();
  return summary;
}

}  // namespace safeite::qd
