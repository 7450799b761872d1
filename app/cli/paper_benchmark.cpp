// SPDX-License-Identifier: GPL-3.0-or-later
#include "paper_benchmark.h"

#include <stdexcept>

#include <cmath>
#include <cstdio>
#include <string>

namespace pdm {
namespace {


std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string fmt2(const char* f, double a, double b) {
  char buf[96];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

}  // namespace

BenchmarkRun runBenchmark(const BenchmarkJob& job, std::shared_ptr<const ReplanningProblem> problem,
                          const PlannerRegistry& registry) {
  PlannerParams params = registry.paramsFor(job.planner);
  if (job.planner == "pf") {
    params.set("particles", std::to_string(job.particles));
    params.set("seed", std::to_string(job.seed));
  }
  for (const auto& [name, value] : job.params) params.set(name, value);  // ConfigurationError names it
  auto planner = registry.create(job.planner, params);
  // The deadline counts from here, so a queued job gets its whole budget.
  StopCondition stop;
  if (job.time_limit_s > 0.0) stop = StopCondition::after(std::chrono::duration<double>(job.time_limit_s));
  if (job.max_legs > 0) stop = stop | StopCondition::maxLegs(job.max_legs);
  const PlanResult r = planner->solve(std::move(problem), stop, nullptr);
  BenchmarkRun run;
  run.job = job;
  run.status = r.status;
  run.has_solution = r.has_solution;
  run.reward = r.has_solution ? r.best_reward : 0.0;
  run.counters = r.counters;
  run.wall_s = r.wall_s;
  run.route = r.best_route;
  run.history = r.history;
  return run;
}

MeanStd meanStd(const std::vector<double>& v) {
  MeanStd m;
  if (v.empty()) return m;
  for (double x : v) m.mean += x;
  m.mean /= static_cast<double>(v.size());
  if (v.size() > 1) {
    double s = 0.0;
    for (double x : v) s += (x - m.mean) * (x - m.mean);
    m.std = std::sqrt(s / static_cast<double>(v.size() - 1));
  }
  return m;
}

const BenchmarkRun* PaperBenchmark::bt(int scenario) const {
  for (const BenchmarkRun& r : runs)
    if (r.job.scenario == scenario && r.job.planner == "bt") return &r;
  return nullptr;
}

std::vector<const BenchmarkRun*> PaperBenchmark::pf(int scenario, int particles) const {
  std::vector<const BenchmarkRun*> out;
  for (const BenchmarkRun& r : runs)
    if (r.job.scenario == scenario && r.job.planner == "pf" && r.job.particles == particles) out.push_back(&r);
  return out;
}

void writePaperTablesMarkdown(const PaperBenchmark& b, std::ostream& out) {
  using Ref = PaperReference;
  const int n = static_cast<int>(b.scenario_names.size());
  out << "## Table 2. Backtracking search results (ours | paper)\n\n"
      << "| scenario | R | n | R/n | R paper | n paper | R/n paper | legs | legs uncached | wall s |\n"
      << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (int i = 0; i < n; ++i) {
    const BenchmarkRun* r = b.bt(i);
    if (!r) continue;
    const int k = b.waypoint_counts[i] - 7;
    const bool ref = k >= 0 && k < 4;
    out << "| " << b.waypoint_counts[i] << " waypoints | " << fmt("%.0f", r->reward) << " | " << r->counters.calls
        << " | " << fmt("%.2f", r->reward / std::max(1L, r->counters.calls)) << " | "
        << (ref ? fmt("%.0f", Ref::bt_reward[k]) : "-") << " | " << (ref ? fmt("%.0f", Ref::bt_calls[k]) : "-")
        << " | " << (ref ? fmt("%.2f", Ref::bt_reward[k] / Ref::bt_calls[k]) : "-") << " | " << r->counters.legs
        << " | " << r->counters.legs_uncached << " | " << fmt("%.3f", r->wall_s) << " |\n";
  }
  for (int t = 0; t < 3; ++t) {
    out << "\n## Table " << 3 + t << ". Particle filter results (K=" << kPaperParticleCounts[t] << ") (ours | paper)\n\n"
        << "| scenario | mu_R (sigma_R) | mu_n (sigma_n) | mu_R/mu_n | paper mu_R (sigma_R) | paper mu_n (sigma_n) "
           "| paper mu_R/mu_n | % of BT optimum | legs | wall s |\n"
        << "|---|---|---|---|---|---|---|---|---|---|\n";
    for (int i = 0; i < n; ++i) {
      const auto runs = b.pf(i, kPaperParticleCounts[t]);
      if (runs.empty()) continue;
      std::vector<double> rew, calls, legs, wall;
      for (const auto* r : runs) {
        rew.push_back(r->reward);
        calls.push_back(static_cast<double>(r->counters.calls));
        legs.push_back(static_cast<double>(r->counters.legs));
        wall.push_back(r->wall_s);
      }
      const MeanStd mr = meanStd(rew), mc = meanStd(calls), ml = meanStd(legs), mw = meanStd(wall);
      const int k = b.waypoint_counts[i] - 7;
      const bool ref = k >= 0 && k < 4;
      const BenchmarkRun* bt = b.bt(i);
      out << "| " << b.waypoint_counts[i] << " waypoints | " << fmt2("%.1f (%.1f)", mr.mean, mr.std) << " | "
          << fmt2("%.1f (%.1f)", mc.mean, mc.std) << " | " << fmt("%.2f", mr.mean / std::max(1.0, mc.mean)) << " | "
          << (ref ? fmt2("%.1f (%.1f)", Ref::pf_reward_mean[t][k], Ref::pf_reward_std[t][k]) : "-") << " | "
          << (ref ? fmt2("%.1f (%.1f)", Ref::pf_calls_mean[t][k], Ref::pf_calls_std[t][k]) : "-") << " | "
          << (ref ? fmt("%.2f", Ref::pf_reward_mean[t][k] / Ref::pf_calls_mean[t][k]) : "-") << " | "
          << (bt && bt->reward > 0 ? fmt("%.1f", 100.0 * mr.mean / bt->reward) : "-") << " | "
          << fmt("%.0f", ml.mean) << " | " << fmt("%.4f", mw.mean) << " |\n";
    }
  }
}

void writePaperTablesCsv(const PaperBenchmark& b, std::ostream& out) {
  using Ref = PaperReference;
  out << "table,planner,particles,waypoints,runs,reward_mean,reward_std,calls_mean,calls_std,calls_unique_mean,"
         "legs_mean,legs_uncached_mean,wall_s_mean,paper_reward_mean,paper_reward_std,paper_calls_mean,"
         "paper_calls_std\n";
  const int n = static_cast<int>(b.scenario_names.size());
  auto row = [&](int table, const std::string& planner, int particles, int i,
                 const std::vector<const BenchmarkRun*>& runs, double pr, double prs, double pc, double pcs) {
    std::vector<double> rew, calls, uniq, legs, unc, wall;
    for (const auto* r : runs) {
      rew.push_back(r->reward);
      calls.push_back(static_cast<double>(r->counters.calls));
      uniq.push_back(static_cast<double>(r->counters.calls_unique));
      legs.push_back(static_cast<double>(r->counters.legs));
      unc.push_back(static_cast<double>(r->counters.legs_uncached));
      wall.push_back(r->wall_s);
    }
    const MeanStd mr = meanStd(rew), mc = meanStd(calls);
    out << table << "," << planner << "," << particles << "," << b.waypoint_counts[i] << "," << runs.size() << ","
        << mr.mean << "," << mr.std << "," << mc.mean << "," << mc.std << "," << meanStd(uniq).mean << ","
        << meanStd(legs).mean << "," << meanStd(unc).mean << "," << meanStd(wall).mean << "," << pr << "," << prs
        << "," << pc << "," << pcs << "\n";
  };
  for (int i = 0; i < n; ++i) {
    const int k = b.waypoint_counts[i] - 7;
    const bool ref = k >= 0 && k < 4;
    if (const BenchmarkRun* r = b.bt(i))
      row(2, "bt", 0, i, {r}, ref ? Ref::bt_reward[k] : NAN, 0.0, ref ? Ref::bt_calls[k] : NAN, 0.0);
    for (int t = 0; t < 3; ++t) {
      const auto runs = b.pf(i, kPaperParticleCounts[t]);
      if (runs.empty()) continue;
      row(3 + t, "pf", kPaperParticleCounts[t], i, runs, ref ? Ref::pf_reward_mean[t][k] : NAN,
          ref ? Ref::pf_reward_std[t][k] : NAN, ref ? Ref::pf_calls_mean[t][k] : NAN,
          ref ? Ref::pf_calls_std[t][k] : NAN);
    }
  }
}

}  // namespace pdm
