// SPDX-License-Identifier: GPL-3.0-or-later
#include "numpy_table.h"

#include <pybind11/numpy.h>

#include <memory>
#include <vector>

namespace pdm::python {

namespace py = pybind11;

py::dict tableToDict(api::Table&& table) {
  py::dict out;
  for (std::size_t i = 0; i < table.names.size() && i < table.columns.size(); ++i) {
    auto owned = std::make_unique<std::vector<double>>(std::move(table.columns[i]));
    const std::vector<double>& column = *owned;
    py::capsule base(owned.get(), [](void* p) { delete static_cast<std::vector<double>*>(p); });
    owned.release();  // the capsule owns it now
    out[py::str(table.names[i])] =
        py::array_t<double>({static_cast<py::ssize_t>(column.size())},
                            {static_cast<py::ssize_t>(sizeof(double))}, column.data(), base);
  }
  table.columns.clear();
  table.names.clear();
  return out;
}

}  // namespace pdm::python
