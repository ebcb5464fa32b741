#pragma once
// A typed task farm on threads: every task is handed to the next free worker thread (dynamic
// scheduling, as slow and fast tasks mix), and the results come back in task order. Its MPI
// counterpart over ranks is qd::MpiTaskFarm (safeite/qd/mpi_task_farm.hpp); both take a function
// Result(const Task&, index) so that one task function serves either.
//
//   ThreadTaskFarm<RunSpec, RunOutcome> farm(threads, [&](const RunSpec& s, std::uint64_t) { ... });
//   const std::vector<RunOutcome> outcomes = farm.run(specs, [&](std::size_t done) { progress(done); });

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <type_traits>
#include <vector>

#include "safeite/core/error.hpp"

namespace safeite {

template <class Task, class Result>
class ThreadTaskFarm {
  static_assert(!std::is_same_v<Result, bool>,
                "std::vector<bool> packs bits: threads cannot write it safely");

 public:
  // `index`: the task's position in the list given to run() (e.g. an evaluation number).
  using Function = std::function<Result(const Task& task, std::uint64_t index)>;
  // Called on the calling thread with the number of finished tasks.
  using Progress = std::function<void(std::size_t done)>;

  // `threads` >= 1 (InvalidArgument otherwise).
  ThreadTaskFarm(int threads, Function function) : threads_(threads), function_(std::move(function)) {
    if (threads_ < 1)
      throw InvalidArgument("ThreadTaskFarm: threads must be >= 1, got " + std::to_string(threads_));
    if (!function_) throw InvalidArgument("ThreadTaskFarm: empty task function");
  }

  int threads() const { return threads_; }

  // Runs every task and returns the results in task order. `progress` (optional) is called about
  // every `poll` while tasks run, and once at the end. The first task that throws stops the
  // hand-out of further tasks; once the started ones have finished, its exception is rethrown.
  std::vector<Result> run(const std::vector<Task>& tasks, const Progress& progress = {},
                          std::chrono::milliseconds poll = std::chrono::milliseconds(200)) const {
    std::vector<Result> results(tasks.size());
    State state;
    const int n_workers =
        static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(threads_), tasks.size()));
    std::vector<std::thread> pool;
    pool.reserve(static_cast<std::size_t>(n_workers));
    for (int t = 0; t < n_workers; ++t) pool.emplace_back([&] { work(tasks, results, state); });
    {
      std::unique_lock<std::mutex> lock(state.mutex);
      while (state.finished < n_workers) {
        state.changed.wait_for(lock, poll);
        if (progress) {
          lock.unlock();
          progress(state.done.load());
          lock.lock();
        }
      }
    }
    for (auto& t : pool) t.join();
    if (state.error) std::rethrow_exception(state.error);
    if (progress) progress(state.done.load());
    return results;
  }

 private:
  struct State {
    std::atomic<std::size_t> next{0};
    std::atomic<std::size_t> done{0};
    std::atomic<bool> stop{false};
    std::mutex mutex;  // guards error, finished
    std::condition_variable changed;
    std::exception_ptr error;
    int finished = 0;  // worker threads that have returned
  };

  void work(const std::vector<Task>& tasks, std::vector<Result>& results, State& state) const {
    while (!state.stop) {
      const std::size_t i = state.next++;
      if (i >= tasks.size()) break;
      try {
        results[i] = function_(tasks[i], static_cast<std::uint64_t>(i));
      } catch (...) {
        std::lock_guard<std::mutex> lock(state.mutex);
        if (!state.error) state.error = std::current_exception();
        state.stop = true;
      }
      ++state.done;
    }
    std::lock_guard<std::mutex> lock(state.mutex);
    ++state.finished;
    state.changed.notify_all();
  }

  int threads_;
  Function function_;
};

}  // namespace safeite
