// A fixed set of worker threads that run a batch of independent tasks and wait for all of them
// (DESIGN.md section 6: the CPU side of per-object work - masks, contours, ICP solves - runs on
// a worker pool while the GPU runs the other objects' command buffers). Each task must own what
// it writes: the pool gives no ordering between the tasks of one batch.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace slamm {

class WorkerPool {
 public:
  // threads <= 1: no threads; run_all() runs the tasks one after another on the caller's.
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  // Runs every task and returns when all have finished; rethrows the first task's exception
  // (after the others finished).
  void run_all(const std::vector<std::function<void()>>& tasks);

  int threads() const noexcept { return static_cast<int>(workers_.size()); }

 private:
  void work();

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::vector<std::function<void()>>* batch_ = nullptr;
  std::size_t next_ = 0, finished_ = 0;
  std::exception_ptr error_;
  bool stop_ = false;
};

}  // namespace slamm
