// SPDX-License-Identifier: GPL-3.0-or-later
// The one file that includes Ceres Solver (docs/architecture.md: every third-party API behind one file).
#include "identification/least_squares.h"
#include "pdm/error.h"

#include <ceres/ceres.h>

#include <mutex>
#include <stdexcept>

namespace pdm {
namespace {

// One residual block as a Ceres cost with a central-difference Jacobian of absolute steps: Ceres' own
// numeric differentiation scales its step with |x|, which for a log-scale parameter near 0 is far below
// the simulation's integration noise.
class FiniteDifferenceCost final : public ceres::CostFunction {
 public:
  FiniteDifferenceCost(const ResidualBlock& block, const LeastSquaresProblem& problem, long& evaluations)
      : block_(block), problem_(problem), evaluations_(evaluations) {
    set_num_residuals(block.size);
    mutable_parameter_block_sizes()->push_back(problem.parameters);
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const int n = problem_.parameters;
    const double* x = parameters[0];
    ++evaluations_;
    if (!block_.evaluate(x, residuals)) return false;
    if (!jacobians || !jacobians[0]) return true;
    std::vector<double> xp(x, x + n), plus(block_.size), minus(block_.size);
    for (int j = 0; j < n; ++j) {
      const double h = problem_.step[j];
      const bool can_up = x[j] + h <= problem_.upper[j];
      const bool can_down = x[j] - h >= problem_.lower[j];
      double span = 0.0;
      xp[j] = can_up ? x[j] + h : x[j];
      ++evaluations_;
      if (can_up && !block_.evaluate(xp.data(), plus.data())) return false;
      if (!can_up) std::copy(residuals, residuals + block_.size, plus.begin());
      span += can_up ? h : 0.0;
      xp[j] = can_down ? x[j] - h : x[j];
      if (can_down) {
        ++evaluations_;
        if (!block_.evaluate(xp.data(), minus.data())) return false;
      } else {
        std::copy(residuals, residuals + block_.size, minus.begin());
      }
      span += can_down ? h : 0.0;
      xp[j] = x[j];
      if (span == 0.0) return false;  // a step wider than the box: nothing to difference
      for (int i = 0; i < block_.size; ++i) jacobians[0][i * n + j] = (plus[i] - minus[i]) / span;
    }
    return true;
  }

 private:
  const ResidualBlock& block_;
  const LeastSquaresProblem& problem_;
  long& evaluations_;
};

class Progress final : public ceres::IterationCallback {
 public:
  Progress(const LeastSquaresOptions& o, const long& evaluations, bool& stopped)
      : options_(o), evaluations_(evaluations), stopped_(stopped) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    if (!options_.on_iteration) return ceres::SOLVER_CONTINUE;
    // A rejected step reports the cost of the point it tried; the solver stays where it was.
    if (s.iteration == 0 || s.step_is_successful) best_cost_ = s.cost;
    if (options_.on_iteration({s.iteration, best_cost_, evaluations_})) return ceres::SOLVER_CONTINUE;
    stopped_ = true;
    return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
  }

 private:
  const LeastSquaresOptions& options_;
  const long& evaluations_;
  bool& stopped_;
  double best_cost_ = 0.0;
};

// Ceres logs through glog; a singular covariance is an outcome we report, not a message for stderr.
void quietGlog() {
  static std::once_flag once;
  std::call_once(once, [] { FLAGS_minloglevel = google::GLOG_FATAL; });
}

void checkProblem(const LeastSquaresProblem& p, const std::vector<double>& x0) {
  const auto n = static_cast<std::size_t>(p.parameters);
  if (p.parameters < 1 || x0.size() != n || p.lower.size() != n || p.upper.size() != n || p.step.size() != n)
    throw ConfigurationError("solveLeastSquares: parameter sizes disagree");
  for (std::size_t j = 0; j < n; ++j)
    if (!(p.step[j] > 0.0) || !(x0[j] >= p.lower[j] && x0[j] <= p.upper[j]))
      throw ConfigurationError("solveLeastSquares: start outside the bounds or step not positive");
  if (p.blocks.empty()) throw ConfigurationError("solveLeastSquares: no residuals");
}

}  // namespace

LeastSquaresSummary solveLeastSquares(const LeastSquaresProblem& problem, const std::vector<double>& x0,
                                      const LeastSquaresOptions& options) {
  checkProblem(problem, x0);
  quietGlog();
  LeastSquaresSummary out;
  out.x = x0;
  ceres::Problem ceres_problem;
  for (const ResidualBlock& b : problem.blocks)
    ceres_problem.AddResidualBlock(new FiniteDifferenceCost(b, problem, out.evaluations), nullptr,
                                   out.x.data());
  for (int j = 0; j < problem.parameters; ++j) {
    if (std::isfinite(problem.lower[j]))
      ceres_problem.SetParameterLowerBound(out.x.data(), j, problem.lower[j]);
    if (std::isfinite(problem.upper[j]))
      ceres_problem.SetParameterUpperBound(out.x.data(), j, problem.upper[j]);
  }

  ceres::Solver::Options so;
  so.minimizer_type = ceres::TRUST_REGION;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.linear_solver_type = ceres::DENSE_QR;
  so.num_threads = 1;
  so.max_num_iterations = options.max_iterations;
  so.function_tolerance = options.function_tolerance;
  so.gradient_tolerance = options.gradient_tolerance;
  so.parameter_tolerance = options.parameter_tolerance;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  Progress progress(options, out.evaluations, out.stopped);
  so.callbacks.push_back(&progress);
  ceres::Solver::Summary summary;
  ceres::Solve(so, &ceres_problem, &summary);

  out.initial_cost = summary.initial_cost;
  out.final_cost = summary.final_cost;
  out.iterations = static_cast<int>(summary.iterations.size()) - 1;
  out.converged = summary.termination_type == ceres::CONVERGENCE && !out.stopped;
  out.message = out.stopped ? "stopped on request" : summary.message;

  if (options.covariance && summary.IsSolutionUsable() && !out.stopped) {
    ceres::Covariance::Options co;
    co.algorithm_type = ceres::DENSE_SVD;
    co.null_space_rank = 0;  // a singular J^T J has no covariance: report none rather than a pseudo-inverse
    co.num_threads = 1;
    ceres::Covariance covariance(co);
    std::vector<std::pair<const double*, const double*>> blocks{{out.x.data(), out.x.data()}};
    if (covariance.Compute(blocks, &ceres_problem)) {
      out.covariance.assign(static_cast<std::size_t>(problem.parameters) * problem.parameters, 0.0);
      covariance.GetCovarianceBlock(out.x.data(), out.x.data(), out.covariance.data());
    }
  }
  return out;
}

}  // namespace pdm
