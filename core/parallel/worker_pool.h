// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The one worker pool of the core (docs/architecture.md): `threads` - 1 persistent worker threads plus the caller
// run parallelFor's tasks. Results never depend on the thread count as long as task i writes only its own
// output slot i: the pool decides only *who* runs a task, never what it computes. A parallelFor called from
// inside a task (a planner's worker asking the sampled evaluator) runs inline on that thread, so nesting
// never deadlocks. One parallelFor at a time per pool from outside; the pool is not copyable.
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace pdm {

class WorkerPool {
 public:
  // threads >= 1 (values below are taken as 1); 1 runs everything on the caller's thread.
  explicit WorkerPool(int threads = 1);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  [[nodiscard]] int threads() const { return static_cast<int>(workers_.size()) + 1; }

  // Runs task(i) for every i in [0, n) and returns when all have finished. The first exception thrown by
  // a task is rethrown here, after the others have finished; tasks not yet started are then skipped.
  void parallelFor(std::size_t n, const std::function<void(std::size_t)>& task);

  // The number of hardware threads, at least 1 (a default for `--threads`).
  [[nodiscard]] static int hardwareThreads();

 private:
  void workerLoop();
  void runTasks();  // claims indices of the current job until none are left

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;   // workers: a job arrived or the pool closes
  std::condition_variable done_;   // caller: every worker has left the job
  const std::function<void(std::size_t)>* task_ = nullptr;
  std::size_t n_ = 0;
  std::size_t next_ = 0;           // next index to claim (under mutex_)
  std::size_t busy_ = 0;           // workers inside the current job
  unsigned long generation_ = 0;   // counts jobs, so a worker joins each job once
  bool closing_ = false;
  std::exception_ptr error_;
};

}  // namespace pdm
