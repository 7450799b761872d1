// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A pdm::api::Table as a dict of float64 numpy arrays, column name -> array, in the table's column order.
// Each column's buffer is moved (not copied) into a heap vector owned by a capsule that is the array's base,
// so the one copy of a trajectory is the core's, from its samples into columns.
#include <pybind11/pybind11.h>

#include "pdm/values.h"

namespace pdm::python {

[[nodiscard]] pybind11::dict tableToDict(api::Table&& table);

}  // namespace pdm::python
