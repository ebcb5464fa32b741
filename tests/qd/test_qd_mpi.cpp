// Run with `mpirun -np 3`: rank 0 builds a planar-arm map with the MPI evaluator (2 workers) and
// checks it equals the serial run with the same seed, that a map it writes loads back, and that a
// worker's exception reaches rank 0 as an error instead of a hang; then the typed task farm under
// it with strings in and integers out. Exit code 0 = pass.

#include <cstdio>
#include <stdexcept>
#include <string>

#include "safeite/core/config.hpp"
#include "safeite/core/error.hpp"
#include "safeite/qd/archive_file.hpp"
#include "safeite/qd/mpi_evaluator.hpp"
#include "safeite/qd/planar_arm.hpp"
#include "safeite/qd/run.hpp"

using namespace safeite;
using namespace safeite::qd;

namespace {

int failures = 0;

void check(bool ok, const char* what) {
  std::printf("%s: %s\n", ok ? "ok" : "FAILED", what);
  if (!ok) ++failures;
}

MapElites make() {
  const PlanarArm arm;
  MapElitesConfig c;
  c.initial_batch = 100;
  c.batch_size = 64;
  return MapElites(c, Archive(arm.archive_config(32), arm.solution_dim()), Rng(2026));
}

// CMA-ME, CMA-MAE and iso+line under the bandit: one batch holds several emitters' asks.
MapElites make_with_emitters() {
  const PlanarArm arm;
  const MapElitesConfig c = parse_map_elites_config(config::Node::parse(
      "{initial_batch: 100, emitters: [{type: cma_me, count: 2, batch_size: 20}, {type: cma_mae, count: 2,"
      " batch_size: 20}, {type: variation, batch_size: 40}], scheduler: {type: bandit, active: 3}}",
      "test_qd_mpi"));
  return MapElites(c, Archive(arm.archive_config(32), arm.solution_dim()), Rng(2026));
}

}  // namespace

int main(int argc, char** argv) {
  MpiSession mpi(argc, argv);
  const PlanarArm arm;
  const EvaluationFunction function = [&arm](const std::vector<double>& x, std::uint64_t eval_index) {
    if (x[0] < 0.0) throw std::runtime_error("synthetic failure");
    Evaluation e = arm.evaluate(x);
    if (eval_index % 97 == 13) {
      e.valid = false;
      e.reason = "synthetic invalid";
    }
    return e;
  };
  MpiEvaluator evaluator(MPI_COMM_WORLD, function, /*chunk=*/3);
  // The typed farm under the evaluator, with other types: words in, their length + index out.
  MpiTaskFarm<std::string, std::uint64_t> words(MPI_COMM_WORLD,
                                                [](const std::string& w, std::uint64_t index) {
                                                  if (w == "boom")
                                                    throw std::runtime_error("synthetic word failure");
                                                  return static_cast<std::uint64_t>(w.size()) + 100 * index;
                                                });
  if (!evaluator.is_root()) {
    evaluator.serve();
    words.serve();  // after the evaluator's shutdown
    return 0;
  }
  check(evaluator.workers() == 2, "two worker ranks");
  RunOptions options;
  options.max_evaluations = 4000;
  MapElites parallel = make();
  run_map_elites(parallel, evaluator, options);
  MapElites serial = make();
  SerialEvaluator serial_evaluator(function);
  run_map_elites(serial, serial_evaluator, options);
  check(parallel.archive() == serial.archive(), "MPI archive equals the serial archive");
  check(parallel.invalid_evaluations() == serial.invalid_evaluations() && parallel.invalid_evaluations() > 0,
        "invalid evaluations counted alike");
  check(parallel.archive().size() > 500, "the map is filled");
  MapElites parallel_emitters = make_with_emitters();
  run_map_elites(parallel_emitters, evaluator, options);
  MapElites serial_emitters = make_with_emitters();
  run_map_elites(serial_emitters, serial_evaluator, options);
  check(parallel_emitters.archive() == serial_emitters.archive() && parallel_emitters.archive().size() > 300,
        "emitters: MPI archive equals the serial archive");

  if (argc > 1) {
    ArchiveMetadata meta;
    meta.seed = 2026;
    save_checkpoint(argv[1], parallel, meta);
    check(load_archive(argv[1]).archive == parallel.archive(), "rank 0 wrote a valid map");
  }

  // A worker exception is reported on rank 0, and the workers keep serving.
  std::vector<std::vector<double>> batch(7, std::vector<double>(10, 0.5));
  batch[4][0] = -1.0;
  std::vector<Evaluation> results;
  bool reported = false;
  try {
    evaluator.evaluate(batch, 1000, results);
  } catch (const Error& e) {
    reported =
        std::string(e.what()).find("failed on evaluation 1004: synthetic failure") != std::string::npos;
    std::printf("error message: %s\n", e.what());
  }
  check(reported, "worker exception reported to rank 0");
  batch[4][0] = 0.5;
  evaluator.evaluate(batch, 2000, results);
  check(results.size() == 7 && results[6].valid, "workers still serve after a failure");
  evaluator.shutdown();

  const std::vector<std::string> tasks = {"a", "bb", "", "dddd", "eeeee"};
  std::vector<std::uint64_t> lengths;
  words.run(tasks, 10, lengths);
  check(lengths == std::vector<std::uint64_t>({1001, 1102, 1200, 1304, 1405}),
        "typed farm: results in task order");
  bool word_reported = false;
  try {
    words.run({"x", "boom", "y"}, 0, lengths);
  } catch (const Error& e) {
    word_reported =
        std::string(e.what()).find("failed on task 1: synthetic word failure") != std::string::npos;
    std::printf("error message: %s\n", e.what());
  }
  check(word_reported, "typed farm: a task's exception is reported to rank 0");
  words.shutdown();
  std::printf("%s\n", failures == 0 ? "PASS" : "FAIL");
  return failures == 0 ? 0 : 1;
}
