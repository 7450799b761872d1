// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Bounded nonlinear least squares, min over x of 1/2 sum_b |r_b(x)|^2 with lower <= x <= upper, by Ceres
// Solver's Levenberg-Marquardt with finite-difference Jacobians: the residuals are a black box (a
// simulation), so each Jacobian is central differences with the problem's absolute step per parameter
// (one-sided at a bound). least_squares.cpp is the only file that includes Ceres. Ceres runs on the calling
// thread only and calls the residual functions there, so a solve is deterministic; the problem is borrowed
// for the call.
#include <functional>
#include <string>
#include <vector>

namespace pdm {

struct ResidualBlock {
  int size = 0;
  // Fills r[0..size) at x; false when x is outside the model's domain (the solver then tries a shorter step).
  std::function<bool(const double* x, double* r)> evaluate;
};

struct LeastSquaresProblem {
  int parameters = 0;
  std::vector<ResidualBlock> blocks;
  std::vector<double> lower, upper;  // per parameter; +-infinity for none
  std::vector<double> step;          // per parameter, > 0: the finite-difference step
};

struct LeastSquaresIteration {
  int iteration = 0;
  double cost = 0.0;     // 1/2 sum r^2 at the current point
  long evaluations = 0;  // residual evaluations so far (each block evaluated once counts once)
};

struct LeastSquaresOptions {
  int max_iterations = 100;
  double function_tolerance = 1e-8;    // stop when |d cost| / cost falls below
  double gradient_tolerance = 1e-12;   // stop when max |projected gradient| falls below
  double parameter_tolerance = 1e-10;  // stop when |dx| / (|x| + tol) falls below
  bool covariance = true;              // (J^T J)^-1 at the solution
  // Called after every iteration; returning false stops the solve (the best point so far is kept).
  std::function<bool(const LeastSquaresIteration&)> on_iteration;
};

struct LeastSquaresSummary {
  std::vector<double> x;  // the best point found
  double initial_cost = 0.0, final_cost = 0.0;
  int iterations = 0;
  long evaluations = 0;    // residual evaluations, Jacobians and covariance included
  bool converged = false;  // a tolerance was met
  bool stopped = false;    // on_iteration asked to stop
  std::string message;     // Ceres' reason for ending
  // (J^T J)^-1, parameters x parameters, row-major; empty when not asked for or J^T J is singular.
  std::vector<double> covariance;
};

// Throws std::invalid_argument when the problem's sizes disagree or x0 is outside the bounds.
[[nodiscard]] LeastSquaresSummary solveLeastSquares(const LeastSquaresProblem& problem,
                                                    const std::vector<double>& x0,
                                                    const LeastSquaresOptions& options = {});

}  // namespace pdm
