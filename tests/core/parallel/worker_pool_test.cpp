// SPDX-License-Identifier: GPL-3.0-or-later
// The core's worker pool: every task runs exactly once whatever the thread count, nested calls run inline
// instead of deadlocking, and a task's exception reaches the caller after the others have finished.
#include "parallel/worker_pool.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

namespace pdm {

TEST(WorkerPool, RunsEveryTaskOnceForAnyThreadCount) {
  for (int threads : {1, 2, 3, 8}) {
    WorkerPool pool(threads);
    EXPECT_EQ(pool.threads(), threads);
    for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{1000}}) {
      std::vector<int> runs(n, 0);
      pool.parallelFor(n, [&](std::size_t i) { ++runs[i]; });
      for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(runs[i], 1) << threads << " threads, task " << i;
    }
  }
}

// Every task waits until two tasks are inside at once: with two threads that happens, with one the test would
// hang (and ctest's timeout fail it). No sleep, so the verdict does not depend on the machine's speed.
TEST(WorkerPool, UsesMoreThanOneThreadWhenAsked) {
  WorkerPool pool(2);
  std::mutex mutex;
  std::condition_variable two_inside;
  int inside = 0, most = 0;
  pool.parallelFor(64, [&](std::size_t) {
    std::unique_lock lock(mutex);
    most = std::max(most, ++inside);
    if (most >= 2) two_inside.notify_all();
    two_inside.wait(lock, [&] { return most >= 2; });
    --inside;
  });
  EXPECT_EQ(most, 2);
}

TEST(WorkerPool, NestedCallsRunInlineWithoutDeadlock) {
  WorkerPool pool(2);
  std::vector<std::vector<int>> out(8, std::vector<int>(16, 0));
  pool.parallelFor(8, [&](std::size_t i) {
    pool.parallelFor(16, [&](std::size_t j) { out[i][j] = static_cast<int>(i * 16 + j); });
  });
  for (std::size_t i = 0; i < 8; ++i)
    for (std::size_t j = 0; j < 16; ++j) EXPECT_EQ(out[i][j], static_cast<int>(i * 16 + j));
}

TEST(WorkerPool, RethrowsTheFirstExceptionAndStaysUsable) {
  WorkerPool pool(2);
  EXPECT_THROW(pool.parallelFor(100,
                                [](std::size_t i) {
                                  if (i == 17) throw std::runtime_error("task 17");
                                }),
               std::runtime_error);
  std::atomic<int> count{0};
  pool.parallelFor(10, [&](std::size_t) { ++count; });
  EXPECT_EQ(count.load(), 10);
}

}  // namespace pdm
