// SPDX-License-Identifier: GPL-3.0-or-later
#include "mission/leg_cost_matrix.h"

#include <algorithm>
#include <stdexcept>

#include "pdm/error.h"

namespace pdm {

LegCostMatrix::LegCostMatrix(const std::vector<int>& ids, std::vector<double> values)
    : rows_(ids.size() + 1), values_(std::move(values)) {
  if (values_.size() != rows_ * rows_)
    throw ConfigurationError("LegCostMatrix: values are not (n+1) x (n+1)", "values");
  int max_id = 0;
  for (int id : ids) max_id = std::max(max_id, id);
  // A dense table by id unless the ids are far larger than their count.
  if (static_cast<std::size_t>(max_id) <= 4 * ids.size() + 1024) {
    slot_.assign(static_cast<std::size_t>(max_id) + 1, rows_);
    for (std::size_t i = 0; i < ids.size(); ++i)
      if (ids[i] >= 0) slot_[static_cast<std::size_t>(ids[i])] = i + 1;
  } else {
    for (std::size_t i = 0; i < ids.size(); ++i) sparse_.emplace(ids[i], i + 1);
  }
}

}  // namespace pdm
