// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The tables and figures of `pdm bench op` (bench_op_command.h) from its runs: per instance and planner the
// best score after each budget as a fraction of the reference, per set the mean and the least fraction and
// how many reach the reference, exact's proofs with their times and every proven optimum that is not the
// reference, scores above a reference with their routes, time-to-99 % of the reference against the number
// of nodes, and every final route's re-check (io/op_route_check.h; a route that fails it scores 0 at every
// budget). Borrows the instances and runs; not thread-safe.
#include <limits>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "bench_op_references.h"
#include "io/op_instance.h"
#include "io/op_route_check.h"
#include "mission/replanning_problem.h"
#include "paper_benchmark.h"

namespace pdm::cli {

struct OpBenchInstance {
  OpReference ref;
  OpInstance instance;
  std::shared_ptr<const ReplanningProblem> problem;
};

class OpBenchReport {
 public:
  // `runs`: instance-major, one per planner in `planners` order; `budgets` ascending.
  OpBenchReport(const std::vector<OpBenchInstance>& instances, std::vector<std::string> planners,
                std::vector<double> budgets, const std::vector<BenchmarkRun>& runs);

  void writeMarkdown(std::ostream& md) const;
  // instance,set,nodes,budget,reference,type,planner,seconds,score,fraction,status,wall_s,calls,route_ok
  void writeCsv(std::ostream& csv) const;
  // instance,planner,score,length,budget,check,route (the final route of each run, re-checked)
  void writeRoutes(std::ostream& csv) const;
  // op_fraction.png (mean % of the reference against seconds) and op_time_to_99.png (against nodes).
  bool drawFigures(const std::string& dir, std::string* error) const;
  [[nodiscard]] int routesFailed() const;

 private:
  struct Cell {
    const BenchmarkRun* run = nullptr;
    OpRouteCheck check;
    bool valid = false;            // a route that passed its check (and whose score is the planner's)
    std::vector<double> score_at;  // per budget
    double time_to_99_s = std::numeric_limits<double>::infinity();
  };
  [[nodiscard]] const Cell& cell(std::size_t instance, std::size_t planner) const {
    return cells_[instance * planners_.size() + planner];
  }
  [[nodiscard]] double fraction(std::size_t instance, std::size_t planner, std::size_t budget) const;
  [[nodiscard]] std::string set(std::size_t instance) const;
  [[nodiscard]] std::vector<std::string> sets() const;
  void writeInstances(std::ostream& md) const;
  void writeSummary(std::ostream& md) const;
  void writeExact(std::ostream& md) const;
  void writeAboveReference(std::ostream& md) const;
  void writeTimeTo99(std::ostream& md) const;

  const std::vector<OpBenchInstance>& instances_;
  std::vector<std::string> planners_;
  std::vector<double> budgets_;
  std::vector<Cell> cells_;
};

}  // namespace pdm::cli
