// SPDX-License-Identifier: GPL-3.0-or-later
// The Python module `pdm` (docs/python.md): the public C++ API of the core (include/pdm/) for scripts.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "errors.h"
#include "interruptible.h"
#include "pdm/pdm.h"

namespace py = pybind11;

namespace pdm::python {

std::map<std::string, std::string> paramText(const py::dict& params) {
  std::map<std::string, std::string> out;
  for (const auto& [key, value] : params) {
    std::string text;
    if (py::isinstance<py::bool_>(value))
      text = value.cast<bool>() ? "true" : "false";
    else if (py::isinstance<py::str>(value))
      text = value.cast<std::string>();
    else
      text = py::str(py::repr(value)).cast<std::string>();  // int and float: their shortest exact text
    out[py::str(key).cast<std::string>()] = text;
  }
  return out;
}

}  // namespace pdm::python

PYBIND11_MODULE(pdm, m) {
  m.doc() = "PDM Station: prognostic decision making for UAV mission replanning (docs/python.md).";
  m.attr("__version__") = pdm::api::version();
  pdm::python::registerErrors(m);
  py::class_<pdm::python::Cancel>(
      m, "Cancel", "Pass as cancel= to plan, predict or fly; request() from any thread stops it.")
      .def(py::init<>())
      .def("request", &pdm::python::Cancel::request)
      .def_property_readonly("requested", &pdm::python::Cancel::requested);
  pdm::python::bindScenario(m);
  pdm::python::bindPlan(m);
  pdm::python::bindFlight(m);
  pdm::python::bindPredict(m);
}
