// SPDX-License-Identifier: GPL-3.0-or-later
#include "bench_op_report.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "bench_figures.h"
#include "bench_runner.h"

namespace pdm::cli {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A score counts as reaching a share of the reference within this (scores are sums of integers or decimals).
constexpr double kScoreTolerance = 1e-6;

std::string routeText(const std::vector<int>& route) {
  std::string out = "1";
  for (int id : route) out += "," + std::to_string(id);
  return out;
}

std::string percent(double share) {
  return tableNumber(100.0 * share, "%.1f");
}

}  // namespace

OpBenchReport::OpBenchReport(const std::vector<OpBenchInstance>& instances, std::vector<std::string> planners,
                             std::vector<double> budgets, const std::vector<BenchmarkRun>& runs)
    : instances_(instances), planners_(std::move(planners)), budgets_(std::move(budgets)) {
  cells_.resize(instances_.size() * planners_.size());
  for (std::size_t i = 0; i < instances_.size(); ++i)
    for (std::size_t p = 0; p < planners_.size(); ++p) {
      Cell& c = cells_[i * planners_.size() + p];
      c.run = &runs[i * planners_.size() + p];
      const OpBenchInstance& inst = instances_[i];
      if (c.run->has_solution) {
        c.check = checkOpRoute(inst.instance, c.run->route);
        if (c.check.ok && std::abs(c.check.score - c.run->reward) > kScoreTolerance) {
          c.check.ok = false;
          c.check.problem = "the planner reported " + tableNumber(c.run->reward, "%.10g") +
                            ", the route scores " + tableNumber(c.check.score, "%.10g");
        }
      } else {
        c.check.problem = "no route";
      }
      c.valid = c.check.ok;
      for (double b : budgets_) {
        double best = 0.0;
        for (const AnytimePoint& a : c.run->history)
          if (a.elapsed_s <= b) best = std::max(best, a.best_reward);
        if (b >= c.run->wall_s) best = std::max(best, c.run->reward);
        c.score_at.push_back(c.valid ? best : 0.0);
      }
      const double target = 0.99 * inst.ref.score - kScoreTolerance;
      if (c.valid)
        for (const AnytimePoint& a : c.run->history)
          if (a.best_reward >= target) {
            c.time_to_99_s = a.elapsed_s;
            break;
          }
      if (c.valid && !std::isfinite(c.time_to_99_s) && c.run->reward >= target)
        c.time_to_99_s = c.run->wall_s;
    }
}

double OpBenchReport::fraction(std::size_t i, std::size_t p, std::size_t b) const {
  const double ref = instances_[i].ref.score;
  const double s = cell(i, p).score_at[b];
  return ref > 0.0 ? s / ref : (s >= 0.0 ? 1.0 : 0.0);
}

std::string OpBenchReport::set(std::size_t i) const {
  const OpBenchInstance& inst = instances_[i];
  if (inst.ref.source == "EA4OP")
    return inst.instance.size() >= 100 ? "OPLib 100-400 nodes" : "OPLib < 100 nodes";
  const std::size_t slash = inst.ref.instance.find('/');
  return slash == std::string::npos ? std::string("classic") : inst.ref.instance.substr(0, slash);
}

std::vector<std::string> OpBenchReport::sets() const {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < instances_.size(); ++i)
    if (std::find(out.begin(), out.end(), set(i)) == out.end()) out.push_back(set(i));
  return out;
}

void OpBenchReport::writeInstances(std::ostream& md) const {
  md << "### Per instance: % of the reference after each budget\n\n| instance | nodes | budget | reference |";
  std::string rule = "|---|---|---|---|";
  for (const std::string& p : planners_)
    for (double b : budgets_) {
      md << " " << p << " " << tableNumber(b) << " s |";
      rule += "---|";
    }
  md << " final scores |\n" << rule << "---|\n";
  for (std::size_t i = 0; i < instances_.size(); ++i) {
    const OpBenchInstance& inst = instances_[i];
    md << "| " << inst.ref.instance << " | " << inst.instance.size() << " | "
       << tableNumber(inst.ref.budget, "%.10g") << " | " << tableNumber(inst.ref.score, "%.10g")
       << (inst.ref.proven ? " (opt)" : "") << " |";
    std::string finals;
    for (std::size_t p = 0; p < planners_.size(); ++p) {
      for (std::size_t b = 0; b < budgets_.size(); ++b) md << " " << percent(fraction(i, p, b)) << " |";
      const Cell& c = cell(i, p);
      finals += (p ? ", " : "") + planners_[p] + " " + tableNumber(c.valid ? c.run->reward : 0.0, "%.10g") +
                (c.run->status == PlanStatus::Optimal ? " proven" : "") + (c.valid ? "" : " (check failed)");
    }
    md << " " << finals << " |\n";
  }
}

void OpBenchReport::writeSummary(std::ostream& md) const {
  md << "\n### Per set: mean and least % of the reference, instances at or above it\n\n"
        "| set | instances | planner | seconds | mean % | least % | at reference "
        "|\n|---|---|---|---|---|---|---|\n";
  for (const std::string& s : sets()) {
    std::vector<std::size_t> members;
    for (std::size_t i = 0; i < instances_.size(); ++i)
      if (set(i) == s) members.push_back(i);
    for (std::size_t p = 0; p < planners_.size(); ++p)
      for (std::size_t b = 0; b < budgets_.size(); ++b) {
        double sum = 0.0, least = kInf;
        int at = 0;
        for (std::size_t i : members) {
          const double f = fraction(i, p, b);
          sum += f;
          least = std::min(least, f);
          at += cell(i, p).score_at[b] >= instances_[i].ref.score - kScoreTolerance ? 1 : 0;
        }
        md << "| " << s << " | " << members.size() << " | " << planners_[p] << " | "
           << tableNumber(budgets_[b]) << " | " << percent(sum / static_cast<double>(members.size())) << " | "
           << percent(least) << " | " << at << " of " << members.size() << " |\n";
      }
  }
}

void OpBenchReport::writeExact(std::ostream& md) const {
  for (std::size_t p = 0; p < planners_.size(); ++p) {
    bool any_proof_run = false;
    for (std::size_t i = 0; i < instances_.size(); ++i)
      any_proof_run |= cell(i, p).run->status == PlanStatus::Optimal;
    if (!any_proof_run) continue;
    md << "\n### Proofs of " << planners_[p] << " (run with a budget of " << tableNumber(budgets_.back())
       << " s; the wall time it took)\n\n";
    md << "| set | instances | proven | longest proof s | median proof s |\n|---|---|---|---|---|\n";
    for (const std::string& s : sets()) {
      std::vector<double> times;
      int members = 0;
      for (std::size_t i = 0; i < instances_.size(); ++i) {
        if (set(i) != s) continue;
        ++members;
        const Cell& c = cell(i, p);
        if (c.run->status == PlanStatus::Optimal && c.valid) times.push_back(c.run->wall_s);
      }
      md << "| " << s << " | " << members << " | " << times.size() << " | "
         << (times.empty() ? "-" : tableNumber(*std::max_element(times.begin(), times.end()))) << " | "
         << (times.empty() ? "-" : tableNumber(median(times))) << " |\n";
    }
    for (std::size_t i = 0; i < instances_.size(); ++i) {
      const Cell& c = cell(i, p);
      const OpBenchInstance& inst = instances_[i];
      if (c.run->status != PlanStatus::Optimal || !c.valid ||
          std::abs(c.run->reward - inst.ref.score) <= kScoreTolerance)
        continue;
      md << "- " << inst.ref.instance << ": proven optimum " << tableNumber(c.run->reward, "%.10g")
         << ", the " << inst.ref.source << " reference " << tableNumber(inst.ref.score, "%.10g") << " ("
         << (c.run->reward > inst.ref.score ? "beaten" : "above the proven optimum: the reference is wrong")
         << "); route " << routeText(c.run->route) << ", length " << tableNumber(c.check.length, "%.10g")
         << "\n";
    }
  }
}

void OpBenchReport::writeAboveReference(std::ostream& md) const {
  bool header = false;
  for (std::size_t i = 0; i < instances_.size(); ++i)
    for (std::size_t p = 0; p < planners_.size(); ++p) {
      const Cell& c = cell(i, p);
      if (!c.valid || c.run->reward <= instances_[i].ref.score + kScoreTolerance) continue;
      if (!header) md << "\n### Scores above the reference (routes re-checked)\n\n";
      header = true;
      md << "- " << instances_[i].ref.instance << ": " << planners_[p] << " "
         << tableNumber(c.run->reward, "%.10g") << " > " << tableNumber(instances_[i].ref.score, "%.10g")
         << ", route " << routeText(c.run->route) << ", length " << tableNumber(c.check.length, "%.10g")
         << " of " << tableNumber(instances_[i].ref.budget, "%.10g") << "\n";
    }
}

void OpBenchReport::writeTimeTo99(std::ostream& md) const {
  std::map<std::size_t, std::vector<std::size_t>> by_size;
  for (std::size_t i = 0; i < instances_.size(); ++i) by_size[instances_[i].instance.size()].push_back(i);
  md << "\n### Time to 99 % of the reference against the number of nodes (median s; reached / "
        "instances)\n\n| nodes |";
  std::string rule = "|---|";
  for (const std::string& p : planners_) {
    md << " " << p << " |";
    rule += "---|";
  }
  md << "\n" << rule << "\n";
  for (const auto& [n, members] : by_size) {
    md << "| " << n << " |";
    for (std::size_t p = 0; p < planners_.size(); ++p) {
      std::vector<double> t;
      for (std::size_t i : members)
        if (std::isfinite(cell(i, p).time_to_99_s)) t.push_back(cell(i, p).time_to_99_s);
      md << " " << (t.empty() ? std::string("-") : tableNumber(median(t))) << " (" << t.size() << "/"
         << members.size() << ") |";
    }
    md << "\n";
  }
}

void OpBenchReport::writeMarkdown(std::ostream& md) const {
  writeInstances(md);
  writeSummary(md);
  writeExact(md);
  writeAboveReference(md);
  writeTimeTo99(md);
  md << "\n- every final route re-checked on the instance's own distances: " << cells_.size() - routesFailed()
     << " of " << cells_.size() << " passed";
  for (std::size_t i = 0; i < instances_.size(); ++i)
    for (std::size_t p = 0; p < planners_.size(); ++p)
      if (cell(i, p).run->has_solution && !cell(i, p).valid)
        md << "; " << instances_[i].ref.instance << " " << planners_[p] << ": " << cell(i, p).check.problem;
  md << ".\n";
}

void OpBenchReport::writeCsv(std::ostream& csv) const {
  csv << "instance,set,nodes,budget,reference,type,planner,seconds,score,fraction,status,wall_s,calls,route_"
         "ok\n";
  for (std::size_t i = 0; i < instances_.size(); ++i)
    for (std::size_t p = 0; p < planners_.size(); ++p)
      for (std::size_t b = 0; b < budgets_.size(); ++b) {
        const OpBenchInstance& inst = instances_[i];
        const Cell& c = cell(i, p);
        csv << inst.ref.instance << "," << set(i) << "," << inst.instance.size() << "," << inst.ref.budget
            << "," << inst.ref.score << "," << inst.ref.source << "," << planners_[p] << "," << budgets_[b]
            << "," << c.score_at[b] << "," << fraction(i, p, b) << "," << planStatusName(c.run->status) << ","
            << c.run->wall_s << "," << c.run->counters.calls << "," << (c.valid ? 1 : 0) << "\n";
      }
}

void OpBenchReport::writeRoutes(std::ostream& csv) const {
  csv << "instance,planner,score,length,budget,check,route\n";
  for (std::size_t i = 0; i < instances_.size(); ++i)
    for (std::size_t p = 0; p < planners_.size(); ++p) {
      const Cell& c = cell(i, p);
      csv << instances_[i].ref.instance << "," << planners_[p] << "," << c.check.score << ","
          << c.check.length << "," << instances_[i].ref.budget << ","
          << (c.valid ? "ok" : "\"" + c.check.problem + "\"") << ",\""
          << (c.run->has_solution ? routeText(c.run->route) : std::string()) << "\"\n";
    }
}

bool OpBenchReport::drawFigures(const std::string& dir, std::string* error) const {
  std::vector<AnytimeCurve> fractions, times;
  std::map<std::size_t, std::vector<std::size_t>> by_size;
  for (std::size_t i = 0; i < instances_.size(); ++i) by_size[instances_[i].instance.size()].push_back(i);
  for (std::size_t p = 0; p < planners_.size(); ++p) {
    AnytimeCurve f{planners_[p], {}, {}}, t{planners_[p], {}, {}};
    for (std::size_t b = 0; b < budgets_.size(); ++b) {
      double sum = 0.0;
      for (std::size_t i = 0; i < instances_.size(); ++i) sum += fraction(i, p, b);
      f.legs.push_back(budgets_[b]);
      f.best_reward.push_back(100.0 * sum / static_cast<double>(std::max<std::size_t>(1, instances_.size())));
    }
    for (const auto& [n, members] : by_size) {
      std::vector<double> v;
      for (std::size_t i : members)
        if (std::isfinite(cell(i, p).time_to_99_s)) v.push_back(cell(i, p).time_to_99_s);
      if (v.empty()) continue;
      t.legs.push_back(static_cast<double>(n));
      t.best_reward.push_back(median(v));
    }
    fractions.push_back(std::move(f));
    times.push_back(std::move(t));
  }
  return drawCurveFigure(fractions, "Orienteering instances: mean % of the reference", "seconds",
                         "% of the reference", dir + "/op_fraction.png", error) &&
         drawCurveFigure(times, "Time to 99 % of the reference (median of the instances that reach it)",
                         "nodes", "seconds", dir + "/op_time_to_99.png", error);
}

int OpBenchReport::routesFailed() const {
  int failed = 0;
  for (const Cell& c : cells_) failed += c.run->has_solution && !c.valid ? 1 : 0;
  return failed;
}

}  // namespace pdm::cli
