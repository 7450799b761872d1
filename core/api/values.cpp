// SPDX-License-Identifier: GPL-3.0-or-later
#include "pdm/values.h"

#include "pdm/error.h"

namespace pdm::api {

const std::vector<double>& Table::column(std::string_view name) const {
  for (std::size_t i = 0; i < names.size() && i < columns.size(); ++i)
    if (names[i] == name) return columns[i];
  throw ConfigurationError("no column '" + std::string(name) + "'", std::string(name));
}

}  // namespace pdm::api
