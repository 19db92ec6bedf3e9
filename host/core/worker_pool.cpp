#include "host/core/worker_pool.h"

namespace slamm {

WorkerPool::WorkerPool(int threads) {
  for (int i = 0; threads > 1 && i < threads; ++i) workers_.emplace_back([this] { work(); });
}

WorkerPool::~WorkerPool() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (auto& w : workers_) w.join();
}

void WorkerPool::run_all(const std::vector<std::function<void()>>& tasks) {
  if (workers_.empty()) {
    for (const auto& t : tasks) t();
    return;
  }
  std::unique_lock lock(mutex_);
  batch_ = &tasks;
  next_ = finished_ = 0;
  error_ = nullptr;
  wake_.notify_all();
  done_.wait(lock, [&] { return finished_ == tasks.size(); });
  batch_ = nullptr;
  if (error_) std::rethrow_exception(error_);
}

void WorkerPool::work() {
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return stop_ || (batch_ != nullptr && next_ < batch_->size()); });
    if (stop_) return;
    const std::function<void()>& task = (*batch_)[next_++];
    lock.unlock();
    std::exception_ptr error;
    try {
      task();
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    if (error && !error_) error_ = error;
    if (++finished_ == batch_->size()) done_.notify_all();
  }
}

}  // namespace slamm
