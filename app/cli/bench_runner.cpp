// SPDX-License-Identifier: GPL-3.0-or-later
#include "bench_runner.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <thread>

#include <unistd.h>

namespace pdm::cli {

std::vector<BenchmarkRun> runAll(const std::vector<BenchmarkJob>& jobs,
                                 const std::vector<std::shared_ptr<const ReplanningProblem>>& problems,
                                 const PlannerRegistry& registry, int threads) {
  std::vector<BenchmarkRun> runs(jobs.size());
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::mutex print;
  const bool terminal = ::isatty(STDERR_FILENO);
  auto worker = [&] {
    for (std::size_t i = next++; i < jobs.size(); i = next++) {
      runs[i] = runBenchmark(jobs[i], problems[jobs[i].scenario], registry);
      const std::size_t d = ++done;
      // A live line on a terminal; in a log, a line per tenth.
      if (!terminal && d % std::max<std::size_t>(1, jobs.size() / 10) != 0 && d != jobs.size()) continue;
      std::lock_guard lock(print);
      std::fprintf(stderr, terminal ? "\r  bench: %zu/%zu runs" : "  bench: %zu/%zu runs\n", d, jobs.size());
      std::fflush(stderr);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (terminal) std::fprintf(stderr, "\n");
  return runs;
}

AnytimeCurve meanCurve(const std::string& label, const std::vector<const BenchmarkRun*>& runs) {
  AnytimeCurve c;
  c.label = label;
  std::vector<double> grid;
  for (const auto* r : runs) {
    for (const AnytimePoint& p : r->history) grid.push_back(static_cast<double>(p.legs));
    grid.push_back(static_cast<double>(r->counters.legs));   // the curve runs on, flat, to the run's end
  }
  std::sort(grid.begin(), grid.end());
  grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
  for (double legs : grid) {
    double sum = 0.0;
    for (const auto* r : runs) {
      double best = 0.0;
      for (const AnytimePoint& p : r->history)
        if (p.legs <= legs) best = p.best_reward;
      sum += best;
    }
    c.legs.push_back(legs);
    c.best_reward.push_back(sum / static_cast<double>(runs.size()));
  }
  return c;
}

void writeAnytimeCsv(const std::vector<AnytimeCurve>& curves, std::ostream& out) {
  out << "planner,legs,best_reward\n";
  for (const AnytimeCurve& c : curves)
    for (std::size_t i = 0; i < c.legs.size(); ++i) out << c.label << "," << c.legs[i] << "," << c.best_reward[i] << "\n";
}

std::optional<BenchTableFiles> openBenchTables(const std::string& out, const std::string& stem) {
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  BenchTableFiles files{std::ofstream(out + "/" + stem + ".md"), std::ofstream(out + "/" + stem + ".csv")};
  if (ec || !files.md || !files.csv) {
    std::cerr << "pdm bench: cannot write into " << out << "\n";
    return std::nullopt;
  }
  return files;
}

int benchThreads(int requested) {
  return requested > 0 ? requested : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

std::string tableNumber(double v, const char* format) {
  char buf[32];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace pdm::cli
