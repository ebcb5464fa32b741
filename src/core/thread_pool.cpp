#include "safeite/core/thread_pool.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "safeite/core/error.hpp"

namespace safeite {

namespace {

// What the workers of one run() share.
struct RunState {
  std::size_t n = 0;
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;  // guards error, finished
  std::condition_variable changed;
  std::exception_ptr error;
  int finished = 0;  // workers that have returned
};

void work(const ThreadPool::Task& task, int worker, RunState& state) {
  while (!state.stop) {
    const std::size_t i = state.next++;
    if (i >= state.n) break;
    try {
      task(i, worker);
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

}  // namespace

ThreadPool::ThreadPool(int threads) : threads_(threads) {
  if (threads_ < 1)
    throw InvalidArgument("ThreadPool: threads must be >= 1, got " + std::to_string(threads_));
}

void ThreadPool::run(std::size_t n, const Task& task, const Progress& progress,
                     std::chrono::milliseconds poll) const {
  if (!task) throw InvalidArgument("ThreadPool: empty task function");
  RunState state;
  state.n = n;
  const int workers = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(threads_), n));
  // Without progress to report, the calling thread is worker 0 instead of waiting idle.
  const int first_thread = progress ? 0 : 1;
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(std::max(0, workers - first_thread)));
  try {
    for (int w = first_thread; w < workers; ++w)
      pool.emplace_back([&task, w, &state] { work(task, w, state); });
  } catch (...) {  // no thread to be had: stop the ones started, then report
    state.stop = true;
    for (auto& t : pool) t.join();
    throw;
  }
  if (!progress && workers > 0) work(task, 0, state);
  {
    std::unique_lock<std::mutex> lock(state.mutex);
    while (state.finished < workers) {
      if (!progress) {
        state.changed.wait(lock);
        continue;
      }
      state.changed.wait_for(lock, poll);
      lock.unlock();
      progress(state.done.load());
      lock.lock();
    }
  }
  for (auto& t : pool) t.join();
  if (state.error) std::rethrow_exception(state.error);
  if (progress) progress(state.done.load());
}

}  // namespace safeite
