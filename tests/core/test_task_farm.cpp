#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <set>
#include <string>
#include <thread>

#include "safeite/core/error.hpp"
#include "safeite/core/task_farm.hpp"

namespace safeite {
namespace {

TEST(ThreadTaskFarm, ResultsComeBackInTaskOrderWithTheirIndex) {
  std::vector<int> tasks(200);
  for (int i = 0; i < 200; ++i) tasks[static_cast<std::size_t>(i)] = 3 * i;
  const ThreadTaskFarm<int, std::string> farm(
      4, [](const int& t, std::uint64_t index) { return std::to_string(t) + "@" + std::to_string(index); });
  const auto results = farm.run(tasks);
  ASSERT_EQ(results.size(), tasks.size());
  for (std::size_t i = 0; i < tasks.size(); ++i)
    EXPECT_EQ(results[i], std::to_string(3 * i) + "@" + std::to_string(i));
}

TEST(ThreadTaskFarm, RunsTasksOnSeveralThreadsAtOnce) {
  // Each task waits (up to 10 s) until two distinct threads have arrived: only a farm that runs
  // two tasks at once gets past it quickly, and `both` records whether that happened.
  std::mutex mutex;
  std::condition_variable arrived;
  std::set<std::thread::id> seen;
  bool both = false;
  const ThreadTaskFarm<int, int> farm(2, [&](const int& t, std::uint64_t) {
    std::unique_lock<std::mutex> lock(mutex);
    seen.insert(std::this_thread::get_id());
    arrived.notify_all();
    both = arrived.wait_for(lock, std::chrono::seconds(10), [&] { return seen.size() >= 2; }) || both;
    return t;
  });
  farm.run(std::vector<int>(6, 1));
  EXPECT_TRUE(both);
  EXPECT_EQ(seen.size(), 2u);
}

TEST(ThreadTaskFarm, FirstErrorStopsTheHandOutAndIsRethrown) {
  std::atomic<int> started{0};
  const ThreadTaskFarm<int, int> farm(1, [&](const int& t, std::uint64_t) {
    ++started;
    if (t == 3) throw IoError("task 3 failed");
    return t;
  });
  std::vector<int> tasks = {0, 1, 2, 3, 4, 5, 6};
  EXPECT_THROW(
      {
        try {
          farm.run(tasks);
        } catch (const IoError& e) {
          EXPECT_STREQ(e.what(), "task 3 failed");
          throw;
        }
      },
      IoError);
  EXPECT_EQ(started.load(), 4) << "one thread: the tasks after the failed one are not started";
}

TEST(ThreadTaskFarm, ReportsProgressAndHandlesNoTasks) {
  std::vector<std::size_t> seen;
  const ThreadTaskFarm<int, int> farm(3, [](const int& t, std::uint64_t) { return t; });
  farm.run(std::vector<int>(10, 1), [&](std::size_t done) { seen.push_back(done); });
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.back(), 10u);
  EXPECT_TRUE(farm.run({}).empty());
}

TEST(ThreadTaskFarm, RefusesZeroThreads) {
  EXPECT_THROW((ThreadTaskFarm<int, int>(0, [](const int& t, std::uint64_t) { return t; })), InvalidArgument);
}

}  // namespace
}  // namespace safeite
