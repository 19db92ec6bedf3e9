// The worker pool that runs per-object work: every task runs once, tasks of one batch run at
// the same time, and a task's exception reaches the caller after the batch finished.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <stdexcept>

#include "host/core/worker_pool.h"

namespace slamm {
namespace {

TEST(WorkerPool, RunsEveryTaskOnceAndWaitsForAll) {
  for (const int threads : {1, 2, 4}) {
    WorkerPool pool(threads);
    for (int batch = 0; batch < 3; ++batch) {
      std::vector<std::atomic<int>> runs(17);
      std::vector<std::function<void()>> tasks;
      for (auto& r : runs) tasks.emplace_back([&r] { ++r; });
      pool.run_all(tasks);
      for (const auto& r : runs) EXPECT_EQ(r.load(), 1) << threads << " threads";
    }
    pool.run_all({});
  }
}

TEST(WorkerPool, TasksOfABatchRunAtTheSameTime) {
  // Each of two tasks waits for the other to start: only a pool that runs them at once ends.
  WorkerPool pool(2);
  std::mutex m;
  std::condition_variable cv;
  int started = 0;
  bool both = true;
  const auto task = [&] {
    std::unique_lock lock(m);
    ++started;
    cv.notify_all();
    both = cv.wait_for(lock, std::chrono::seconds(20), [&] { return started == 2; }) && both;
  };
  pool.run_all({task, task});
  EXPECT_TRUE(both);
}

TEST(WorkerPool, ATasksExceptionReachesTheCallerAfterTheOthersFinished) {
  WorkerPool pool(2);
  std::atomic<int> finished = 0;
  std::vector<std::function<void()>> tasks{[] { throw std::runtime_error("object 3 lost its volume"); }};
  for (int i = 0; i < 6; ++i) tasks.emplace_back([&] { ++finished; });
  EXPECT_THROW(
      try { pool.run_all(tasks); } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "object 3 lost its volume");
        throw;
      },
      std::runtime_error);
  EXPECT_EQ(finished.load(), 6);
  pool.run_all({[&] { ++finished; }});  // the pool still works
  EXPECT_EQ(finished.load(), 7);
}

}  // namespace
}  // namespace slamm
