#include "planner/worker_pool.hpp"

namespace lf::planner {

WorkerPool::WorkerPool(int workers) {
  for (int i = 0; i < workers; ++i) threads_.emplace_back([this] { work(); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (auto& thread : threads_) thread.join();
}

bool WorkerPool::take(std::function<void()>& task) {
  if (next_ >= queue_.size()) return false;
  task = std::move(queue_[next_++]);
  ++running_;
  return true;
}

void WorkerPool::work() {
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return stopping_ || next_ < queue_.size(); });
    if (stopping_) return;
    std::function<void()> task;
    while (take(task)) {
      lock.unlock();
      task();
      lock.lock();
      --running_;
    }
    done_.notify_all();
  }
}

void WorkerPool::run(std::vector<std::function<void()>> tasks) {
  std::lock_guard batch(batch_mutex_);
  std::unique_lock lock(mutex_);
  queue_ = std::move(tasks);
  next_ = 0;
  wake_.notify_all();
  std::function<void()> task;
  while (take(task)) {  // the caller works too
    lock.unlock();
    task();
    lock.lock();
    --running_;
  }
  done_.wait(lock, [&] { return next_ >= queue_.size() && running_ == 0; });
  queue_.clear();
  next_ = 0;
}

}  // namespace lf::planner
