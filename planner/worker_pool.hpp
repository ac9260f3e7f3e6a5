// A fixed set of worker threads, created once and reused, that run a batch of tasks and wait for
// them all: the planner's parallel refinement uses it so no thread is created in the hot path.
#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace lf::planner {

class WorkerPool {
 public:
  explicit WorkerPool(int workers);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int size() const { return static_cast<int>(threads_.size()); }
  // Runs every task (on the workers and the calling thread) and returns when all are done. One
  // batch at a time: concurrent callers wait for each other.
  void run(std::vector<std::function<void()>> tasks);

 private:
  void work();
  bool take(std::function<void()>& task);

  std::vector<std::thread> threads_;
  std::mutex batch_mutex_;  // one batch at a time
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  std::vector<std::function<void()>> queue_;
  std::size_t next_ = 0;
  std::size_t running_ = 0;
  bool stopping_ = false;
};

}  // namespace lf::planner
