// SPDX-License-Identifier: GPL-3.0-or-later
// The one cancel/progress handle (parallel/work_control.h): a stop from any copy on any thread is seen by
// every copy, withProgress() keeps the token, and reports from many threads reach the sink one at a time.
// No clock: threads are joined before anything is checked.
#include "parallel/work_control.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <string>
#include <thread>
#include <vector>

namespace pdm {
namespace {

TEST(WorkControl, AStopFromAnyCopyOnAnyThreadIsSeenByEveryCopy) {
  const WorkControl original;
  std::vector<WorkControl> copies(8, original);
  const WorkControl other;  // a token of its own
  EXPECT_FALSE(original.stopRequested());
  std::thread stopper([c = copies[5]] { c.requestStop(); });
  stopper.join();
  std::vector<std::thread> readers;
  std::atomic<int> seen{0};
  for (const WorkControl& c : copies) readers.emplace_back([c, &seen] { seen += c.stopRequested() ? 1 : 0; });
  for (std::thread& t : readers) t.join();
  EXPECT_EQ(seen.load(), 8);
  EXPECT_TRUE(original.stopRequested());
  EXPECT_FALSE(other.stopRequested());
  EXPECT_TRUE(original.sharesTokenWith(copies[0]));
  EXPECT_FALSE(original.sharesTokenWith(other));
}

TEST(WorkControl, WithProgressKeepsTheTokenAndChangesOnlyTheSink) {
  long heard = 0;
  const WorkControl silent;
  const WorkControl loud = silent.withProgress([&](long done, long, std::string_view) { heard = done; });
  EXPECT_FALSE(silent.hasProgress());
  EXPECT_TRUE(loud.hasProgress());
  silent.report(3, 9);  // no sink: nothing happens
  EXPECT_EQ(heard, 0);
  loud.report(4, 9, "four");
  EXPECT_EQ(heard, 4);
  loud.requestStop();
  EXPECT_TRUE(silent.stopRequested());
}

TEST(WorkControl, ReportsFromManyThreadsAreSerialised) {
  // The sink is not thread-safe on purpose: an unsynchronised counter and a vector. If two reports ran at
  // once, `inside` would reach 2 (and ThreadSanitizer would flag the vector).
  int inside = 0, most_inside = 0;
  std::vector<std::string> texts;
  const WorkControl control([&](long done, long total, std::string_view text) {
    most_inside = std::max(most_inside, ++inside);
    texts.emplace_back(std::to_string(done) + "/" + std::to_string(total) + " " + std::string(text));
    --inside;
  });
  constexpr int kThreads = 4, kReports = 500;
  std::vector<std::thread> workers;
  for (int t = 0; t < kThreads; ++t)
    workers.emplace_back([control] {
      for (int i = 0; i < kReports; ++i) control.report(i, kReports, "x");
    });
  for (std::thread& w : workers) w.join();
  EXPECT_EQ(most_inside, 1);
  ASSERT_EQ(texts.size(), static_cast<std::size_t>(kThreads * kReports));
  EXPECT_EQ(texts.front().substr(texts.front().find(' ')), " x");
}

}  // namespace
}  // namespace pdm
