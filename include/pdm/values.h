// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Small value types the reports share: a table of named float64 columns (trajectories, curves, telemetry),
// the {mean, quantiles} summary of a sampled quantity, and a point of no return. Plain data; SI units as
// the column and field names say.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "pdm/export.h"

namespace pdm::api {

// Named columns of equal length, in the order of the CSV the command line writes for the same data
// (`simulate --csv`, `predict --csv`, `fly --csv`, `battery --csv`).
struct PDM_API Table {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;  // columns[i] holds the values of names[i]

  [[nodiscard]] std::size_t rows() const noexcept { return columns.empty() ? 0 : columns.front().size(); }
  // Throws pdm::ConfigurationError (where(): the name) when there is no such column.
  [[nodiscard]] const std::vector<double>& column(std::string_view name) const;
};

// A quantity over Monte-Carlo samples: the mean and quantiles (type 7, as numpy's default).
struct Summary {
  double mean = 0.0, p5 = 0.0, p25 = 0.0, p50 = 0.0, p75 = 0.0, p95 = 0.0;
};

// The end of the first interval from which a direct return home is predicted to get home (docs/formats.md
// section 3, `simulate --json` point_of_no_return).
struct PointOfNoReturn {
  enum class Kind { At, Always, Never };
  Kind kind = Kind::Never;                 // Always: from every point of the flight; Never: from none
  double t_s = 0.0, x_m = 0.0, y_m = 0.0;  // Kind::At
};

}  // namespace pdm::api
