// SPDX-License-Identifier: GPL-3.0-or-later
#include "identification/least_squares.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace pdm {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// y = a + b x at x = 0..9 with a known residual pattern: linear least squares, so the solution and
// (J^T J)^-1 have closed forms to compare with.
LeastSquaresProblem lineProblem(const std::vector<double>& y) {
  LeastSquaresProblem p;
  p.parameters = 2;
  p.lower = {-kInf, -kInf};
  p.upper = {kInf, kInf};
  p.step = {1e-3, 1e-3};
  p.blocks.push_back({static_cast<int>(y.size()), [y](const double* x, double* r) {
                        for (std::size_t i = 0; i < y.size(); ++i)
                          r[i] = x[0] + x[1] * static_cast<double>(i) - y[i];
                        return true;
                      }});
  return p;
}

TEST(LeastSquares, SolvesALineAndItsCovarianceIsTheClosedForm) {
  std::vector<double> y;
  for (int i = 0; i < 10; ++i) y.push_back(1.5 + 0.25 * i + (i % 2 ? 0.01 : -0.01));
  LeastSquaresOptions tight;  // to the last digits: the closed form is exact
  tight.function_tolerance = 1e-15;
  tight.parameter_tolerance = 1e-15;
  const LeastSquaresSummary s = solveLeastSquares(lineProblem(y), {0.0, 0.0}, tight);
  EXPECT_TRUE(s.converged) << s.message;
  // Normal equations with n = 10, sum x = 45, sum x^2 = 285.
  double sy = 0, sxy = 0;
  for (int i = 0; i < 10; ++i) {
    sy += y[i];
    sxy += i * y[i];
  }
  const double det = 10.0 * 285.0 - 45.0 * 45.0;
  EXPECT_NEAR(s.x[0], (285.0 * sy - 45.0 * sxy) / det, 1e-9);
  EXPECT_NEAR(s.x[1], (10.0 * sxy - 45.0 * sy) / det, 1e-9);
  ASSERT_EQ(s.covariance.size(), 4u);
  EXPECT_NEAR(s.covariance[0], 285.0 / det, 1e-9);
  EXPECT_NEAR(s.covariance[1], -45.0 / det, 1e-9);
  EXPECT_NEAR(s.covariance[3], 10.0 / det, 1e-9);
  EXPECT_GT(s.evaluations, 5);
}

TEST(LeastSquares, ASingularProblemHasNoCovariance) {
  LeastSquaresProblem p = lineProblem({1, 2, 3});
  p.parameters = 3;  // the third parameter changes nothing
  p.lower.push_back(-kInf);
  p.upper.push_back(kInf);
  p.step.push_back(1e-3);
  const LeastSquaresSummary s = solveLeastSquares(p, {0.0, 0.0, 0.0});
  EXPECT_NEAR(s.x[0], 1.0, 1e-8);
  EXPECT_TRUE(s.covariance.empty());
}

TEST(LeastSquares, BoundsHoldAndDifferencesAreOneSidedThere) {
  LeastSquaresProblem p = lineProblem({1, 2, 3, 4});  // a = 1 unconstrained; held at 1.2
  p.lower[0] = 1.2;
  int outside = 0;
  const auto inner = p.blocks[0].evaluate;
  p.blocks[0].evaluate = [&, inner](const double* x, double* r) {
    if (x[0] < 1.2) ++outside;
    return inner(x, r);
  };
  const LeastSquaresSummary s = solveLeastSquares(p, {2.0, 0.0});
  EXPECT_GE(s.x[0], 1.2);
  EXPECT_NEAR(s.x[0], 1.2, 1e-6);
  EXPECT_EQ(outside, 0);
}

TEST(LeastSquares, TheCallbackStopsTheSolve) {
  std::vector<double> y{1, 3, 2, 5, 4};
  int calls = 0;
  LeastSquaresOptions o;
  o.on_iteration = [&](const LeastSquaresIteration& it) {
    ++calls;
    EXPECT_GE(it.cost, 0.0);
    return false;
  };
  const LeastSquaresSummary s = solveLeastSquares(lineProblem(y), {0.0, 0.0}, o);
  EXPECT_TRUE(s.stopped);
  EXPECT_FALSE(s.converged);
  EXPECT_EQ(calls, 1);
  EXPECT_THROW((void)solveLeastSquares(lineProblem(y), {0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace pdm
