// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/profile_drag_table.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>
#include "pdm/error.h"

namespace pdm {
namespace {

void requireIncreasing(const std::vector<double>& axis, const char* name) {
  if (axis.empty())
    throw ConfigurationError(std::string("ProfileDragTable: ") + name + " is empty", "profile_drag");
  for (std::size_t i = 0; i < axis.size(); ++i) {
    if (!std::isfinite(axis[i]))
      throw ConfigurationError(
          std::string("ProfileDragTable: ") + name + "[" + std::to_string(i) + "] is not finite",
          "profile_drag");
    if (i > 0 && !(axis[i] > axis[i - 1]))
      throw ConfigurationError(std::string("ProfileDragTable: ") + name +
                                   " is not strictly increasing at index " + std::to_string(i),
                               "profile_drag");
  }
}

// Index i of the cell [axis[i], axis[i+1]] holding v (already clamped) and the weight of axis[i+1].
std::pair<std::size_t, double> locate(const std::vector<double>& axis, double v) {
  if (axis.size() == 1) return {0, 0.0};
  const auto it = std::upper_bound(axis.begin(), axis.end(), v);
  std::size_t i = it == axis.begin() ? 0 : static_cast<std::size_t>(it - axis.begin()) - 1;
  i = std::min(i, axis.size() - 2);
  return {i, (v - axis[i]) / (axis[i + 1] - axis[i])};
}

}  // namespace

ProfileDragTable::ProfileDragTable(std::vector<double> alpha_deg, std::vector<double> reynolds,
                                   std::vector<std::vector<double>> cd, std::string source)
    : alpha_deg_(std::move(alpha_deg)),
      reynolds_(std::move(reynolds)),
      cd_(std::move(cd)),
      source_(std::move(source)) {
  requireIncreasing(alpha_deg_, "alpha_deg");
  requireIncreasing(reynolds_, "reynolds");
  if (cd_.size() != reynolds_.size())
    throw ConfigurationError("ProfileDragTable: cd has " + std::to_string(cd_.size()) +
                                 " rows, reynolds has " + std::to_string(reynolds_.size()) + " values",
                             "profile_drag");
  for (std::size_t i = 0; i < cd_.size(); ++i) {
    if (cd_[i].size() != alpha_deg_.size())
      throw ConfigurationError("ProfileDragTable: cd row " + std::to_string(i) + " has " +
                                   std::to_string(cd_[i].size()) + " values, alpha_deg has " +
                                   std::to_string(alpha_deg_.size()),
                               "profile_drag");
    for (double v : cd_[i])
      if (!std::isfinite(v))
        throw ConfigurationError("ProfileDragTable: cd row " + std::to_string(i) + " has a non-finite value",
                                 "profile_drag");
  }
}

double ProfileDragTable::cd(double alpha_rad, double reynolds) const {
  // A default-constructed (empty) table contributes no profile drag, so that code building a VehicleParams
  // by hand still runs; every loaded vehicle has a validated, non-empty table.
  if (cd_.empty()) return 0.0;
  if (std::isnan(alpha_rad) || std::isnan(reynolds)) return std::numeric_limits<double>::quiet_NaN();
  const double a =
      std::clamp(std::abs(alpha_rad) * 180.0 / std::numbers::pi, alpha_deg_.front(), alpha_deg_.back());
  const double re = std::clamp(reynolds, reynolds_.front(), reynolds_.back());
  const auto [j, wa] = locate(alpha_deg_, a);
  const auto [i, wr] = locate(reynolds_, re);
  const std::size_t j1 = std::min(j + 1, alpha_deg_.size() - 1);
  const std::size_t i1 = std::min(i + 1, reynolds_.size() - 1);
  const double low = cd_[i][j] + wa * (cd_[i][j1] - cd_[i][j]);
  const double high = cd_[i1][j] + wa * (cd_[i1][j1] - cd_[i1][j]);
  return low + wr * (high - low);
}

}  // namespace pdm
