#pragma once
// A typed task farm on threads: a list of tasks in, their results out in task order, over the
// one thread pool (safeite/core/thread_pool.hpp: dynamic scheduling and its error rule, the first
// exception rethrown once every worker has stopped, later tasks not started). Its MPI counterpart
// over ranks is qd::MpiTaskFarm (safeite/qd/mpi_task_farm.hpp); both take a function
// Result(const Task&, index) so that one task function serves either.
//
//   ThreadTaskFarm<RunSpec, RunOutcome> farm(threads, [&](const RunSpec& s, std::uint64_t) { ... });
//   const std::vector<RunOutcome> outcomes = farm.run(specs, [&](std::size_t done) { progress(done); });

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <type_traits>
#include <vector>

#include "safeite/core/error.hpp"
#include "safeite/core/thread_pool.hpp"

namespace safeite {

template <class Task, class Result>
class ThreadTaskFarm {
  static_assert(!std::is_same_v<Result, bool>,
                "std::vector<bool> packs bits: threads cannot write it safely");

 public:
  // `index`: the task's position in the list given to run() (e.g. an evaluation number).
  using Function = std::function<Result(const Task& task, std::uint64_t index)>;
  using Progress = ThreadPool::Progress;

  // `threads` >= 1 (InvalidArgument otherwise).
  ThreadTaskFarm(int threads, Function function) : pool_(checked(threads)), function_(std::move(function)) {
    if (!function_) throw InvalidArgument("ThreadTaskFarm: empty task function");
  }

  int threads() const { return pool_.threads(); }

  // Runs every task and returns the results in task order. `progress` (optional) is called about
  // every `poll` while tasks run, and once at the end. The first task that throws stops the
  // hand-out of further tasks; once the started ones have finished, its exception is rethrown.
  std::vector<Result> run(const std::vector<Task>& tasks, const Progress& progress = {},
                          std::chrono::milliseconds poll = std::chrono::milliseconds(200)) const {
    std::vector<Result> results(tasks.size());
    pool_.run(
        tasks.size(),
        [&](std::size_t i, int) { results[i] = function_(tasks[i], static_cast<std::uint64_t>(i)); },
        progress, poll);
    return results;
  }

 private:
  static int checked(int threads) {
    if (threads < 1)
      throw InvalidArgument("ThreadTaskFarm: threads must be >= 1, got " + std::to_string(threads));
    return threads;
  }

  ThreadPool pool_;
  Function function_;
};

}  // namespace safeite
