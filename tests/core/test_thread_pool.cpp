// ThreadPool: every index once with a worker in range, the calling thread as worker 0 without
// progress, and the error rule (first exception rethrown after every worker stopped; tasks not yet
// started never start).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "safeite/core/error.hpp"
#include "safeite/core/thread_pool.hpp"

namespace safeite {
namespace {

// Holds each arriving task until `count` tasks are in flight at once (or 10 s have passed).
class Barrier {
 public:
  explicit Barrier(int count) : count_(count) {}
  bool arrive_and_wait() {
    std::unique_lock<std::mutex> lock(mutex_);
    ++arrived_;
    changed_.notify_all();
    return changed_.wait_for(lock, std::chrono::seconds(10), [&] { return arrived_ >= count_; });
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  int count_;
  int arrived_ = 0;
};

TEST(ThreadPool, RunsEveryIndexOnceOnAWorkerInRange) {
  const ThreadPool pool(3);
  std::vector<int> worker_of(500, -1);
  std::vector<std::atomic<int>> runs(500);
  pool.run(500, [&](std::size_t i, int worker) {
    worker_of[i] = worker;
    ++runs[i];
  });
  for (std::size_t i = 0; i < 500; ++i) {
    EXPECT_EQ(runs[i].load(), 1) << i;
    EXPECT_GE(worker_of[i], 0);
    EXPECT_LT(worker_of[i], 3);
  }
  pool.run(0, [](std::size_t, int) { FAIL() << "no task to run"; });
}

TEST(ThreadPool, WorkersAreDistinctThreadsRunningAtOnce) {
  const ThreadPool pool(3);
  Barrier barrier(3);
  std::mutex mutex;
  std::set<int> workers;
  std::atomic<bool> together{true};
  pool.run(3, [&](std::size_t, int worker) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      workers.insert(worker);
    }
    if (!barrier.arrive_and_wait()) together = false;
  });
  EXPECT_TRUE(together.load());
  EXPECT_EQ(workers, (std::set<int>{0, 1, 2}));
}

TEST(ThreadPool, TheCallerIsWorkerZeroUnlessItReportsProgress) {
  const ThreadPool pool(1);
  std::thread::id ran_on;
  pool.run(1, [&](std::size_t, int) { ran_on = std::this_thread::get_id(); });
  EXPECT_EQ(ran_on, std::this_thread::get_id());
  std::vector<std::size_t> seen;
  pool.run(
      4, [&](std::size_t, int) { ran_on = std::this_thread::get_id(); },
      [&](std::size_t done) { seen.push_back(done); });
  EXPECT_NE(ran_on, std::this_thread::get_id());
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.back(), 4u);
}

TEST(ThreadPool, FirstErrorStopsTheHandOutAndWaitsForRunningTasks) {
  // Tasks 0 and 1 run at once; 1 throws while 0 is still working. run() must return only after
  // task 0 has finished, and rethrow task 1's error.
  const ThreadPool pool(2);
  Barrier barrier(2);
  std::atomic<int> started{0};
  std::atomic<bool> thrown{false}, zero_finished{false};
  std::mutex mutex;
  std::condition_variable changed;
  auto task = [&](std::size_t i, int) {
    ++started;
    barrier.arrive_and_wait();
    if (i == 1) {
      {
        std::lock_guard<std::mutex> lock(mutex);
        thrown = true;
      }
      changed.notify_all();
      throw IoError("task 1 failed");
    }
    std::unique_lock<std::mutex> lock(mutex);
    changed.wait_for(lock, std::chrono::seconds(10), [&] { return thrown.load(); });
    // Still busy after the error: a pool that rethrew at once would return before this flag.
    changed.wait_for(lock, std::chrono::milliseconds(50));
    zero_finished = true;
  };
  try {
    pool.run(10, task);
    FAIL() << "expected the task's error";
  } catch (const IoError& e) {
    EXPECT_STREQ(e.what(), "task 1 failed");
  }
  EXPECT_TRUE(zero_finished.load()) << "rethrown before every worker had stopped";
  // Task 0's worker could take task 2 only had it finished before task 1's error was recorded
  // (a 50 ms window); OneErrorIsRethrownWhenSeveralTasksFail checks the hand-out exactly.
  EXPECT_LE(started.load(), 3);
}

// Both workers' tasks throw: each worker stops at its own error, so exactly two tasks ever start.
TEST(ThreadPool, OneErrorIsRethrownWhenSeveralTasksFail) {
  const ThreadPool pool(2);
  Barrier barrier(2);
  std::atomic<int> started{0};
  try {
    pool.run(10, [&](std::size_t i, int) {
      ++started;
      barrier.arrive_and_wait();
      throw std::runtime_error("task " + std::to_string(i));
    });
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_TRUE(what == "task 0" || what == "task 1") << what;
  }
  EXPECT_EQ(started.load(), 2);
}

TEST(ThreadPool, RefusesZeroThreadsAndAnEmptyTask) {
  EXPECT_THROW(ThreadPool(0), InvalidArgument);
  EXPECT_THROW(ThreadPool(1).run(1, {}), InvalidArgument);
}

}  // namespace
}  // namespace safeite
