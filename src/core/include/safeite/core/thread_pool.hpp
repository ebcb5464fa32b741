#pragma once
// The one thread pool of safe-ite: run(n, task) calls task(index, worker) for every index in
// [0, n) on up to `threads` worker threads, each index handed to the next free worker (dynamic
// scheduling, as slow and fast tasks mix). `worker` in [0, threads) names the thread, so that a
// task can use per-worker state (sim::ThreadedEvaluator's one mjData per worker); results that
// depend only on the index are therefore independent of the thread count and of scheduling.
//
// The error rule: the first task that throws stops the hand-out (tasks not yet started are never
// started); run() waits until every worker has stopped, then rethrows that first exception.
// Later exceptions of tasks already running are dropped.
//
//   ThreadPool pool(threads);
//   pool.run(items.size(), [&](std::size_t i, int worker) { out[i] = work(state[worker], items[i]); });

#include <chrono>
#include <cstddef>
#include <functional>

namespace safeite {

class ThreadPool {
 public:
  using Task = std::function<void(std::size_t index, int worker)>;
  // Called on the calling thread with the number of finished tasks.
  using Progress = std::function<void(std::size_t done)>;

  // `threads` >= 1 (InvalidArgument otherwise).
  explicit ThreadPool(int threads);

  int threads() const { return threads_; }

  // Runs task(i, worker) for i in [0, n) under the error rule above. Without `progress` the calling
  // thread is worker 0; with it, the calling thread calls progress about every `poll` while tasks
  // run and once at the end (not after an error), and the workers are threads of their own.
  void run(std::size_t n, const Task& task, const Progress& progress = {},
           std::chrono::milliseconds poll = std::chrono::milliseconds(200)) const;

 private:
  int threads_;
};

}  // namespace safeite
