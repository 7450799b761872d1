// SPDX-License-Identifier: GPL-3.0-or-later
#include "parallel/worker_pool.h"

#include <algorithm>

namespace pdm {
namespace {

// Set on the pool's own threads and on a caller while it runs tasks: a nested parallelFor runs inline.
thread_local bool t_inside_task = false;

}  // namespace

WorkerPool::WorkerPool(int threads) {
  const int extra = std::max(1, threads) - 1;
  workers_.reserve(static_cast<std::size_t>(extra));
  for (int i = 0; i < extra; ++i) workers_.emplace_back([this] { workerLoop(); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

int WorkerPool::hardwareThreads() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

void WorkerPool::runTasks() {
  while (true) {
    std::size_t i = 0;
    {
      std::lock_guard lock(mutex_);
      if (next_ >= n_) return;
      i = next_++;
    }
    try {
      (*task_)(i);
    } catch (...) {
      std::lock_guard lock(mutex_);
      if (!error_) error_ = std::current_exception();
      next_ = n_;  // skip what has not started
    }
  }
}

void WorkerPool::workerLoop() {
  t_inside_task = true;
  unsigned long seen = 0;
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait(lock, [&] { return closing_ || generation_ != seen; });
    if (closing_) return;
    seen = generation_;
    ++busy_;
    lock.unlock();
    runTasks();
    lock.lock();
    if (--busy_ == 0) done_.notify_all();
  }
}

void WorkerPool::parallelFor(std::size_t n, const std::function<void(std::size_t)>& task) {
  if (n == 0) return;
  if (workers_.empty() || t_inside_task || n == 1) {
    for (std::size_t i = 0; i < n; ++i) task(i);
    return;
  }
  {
    std::lock_guard lock(mutex_);
    task_ = &task;
    n_ = n;
    next_ = 0;
    error_ = nullptr;
    ++generation_;
  }
  wake_.notify_all();
  t_inside_task = true;
  runTasks();
  t_inside_task = false;
  std::exception_ptr error;
  {
    std::unique_lock lock(mutex_);
    // Every index is claimed; wait for the workers still running theirs (or still joining this job).
    done_.wait(lock, [&] { return busy_ == 0; });
    task_ = nullptr;
    n_ = next_ = 0;
    error = error_;
    error_ = nullptr;
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace pdm
