// SPDX-License-Identifier: GPL-3.0-or-later
// pdm.Scenario, pdm.load_scenario, pdm.parse_scenario, pdm.planners.
#include <pybind11/stl.h>

#include "bindings.h"
#include "pdm/pdm.h"

namespace pdm::python {

namespace py = pybind11;

namespace {

const char* typeName(api::ParameterDescription::Type t) {
  switch (t) {
    case api::ParameterDescription::Type::Int:
      return "int";
    case api::ParameterDescription::Type::Double:
      return "float";
    case api::ParameterDescription::Type::Bool:
      return "bool";
    case api::ParameterDescription::Type::Choice:
      return "choice";
  }
  return "choice";
}

}  // namespace

void bindScenario(py::module_& m) {
  py::class_<api::Waypoint>(m, "Waypoint")
      .def_readonly("id", &api::Waypoint::id)
      .def_readonly("name", &api::Waypoint::name)
      .def_readonly("x_m", &api::Waypoint::x_m)
      .def_readonly("y_m", &api::Waypoint::y_m)
      .def_readonly("z_m", &api::Waypoint::z_m)
      .def_readonly("reward", &api::Waypoint::reward)
      .def("__repr__", [](const api::Waypoint& w) {
        return "<pdm.Waypoint " + std::to_string(w.id) + " " + w.name + ">";
      });
  py::class_<api::Scenario>(m, "Scenario", "A mission loaded from a pdm-scenario file (immutable).")
      .def_property_readonly("name", &api::Scenario::name)
      .def_property_readonly("waypoints", &api::Scenario::waypoints)
      .def_property_readonly("initial_route", &api::Scenario::initialRoute)
      .def_property_readonly("fault_count", &api::Scenario::faultCount)
      .def_property_readonly("stochastic", &api::Scenario::stochastic)
      .def_property_readonly("has_uncertainty", &api::Scenario::hasUncertainty)
      .def("to_json", &api::Scenario::toJson, "The scenario as file text.")
      .def("save", &api::Scenario::save, py::arg("path"), "Writes the file atomically (pdm.FileError).")
      .def("__repr__", [](const api::Scenario& s) {
        return "<pdm.Scenario '" + s.name() + "', " + std::to_string(s.waypoints().size()) + " waypoints>";
      });
  m.def("load_scenario", &api::loadScenario, py::arg("path"),
        "Loads and validates a scenario file; pdm.InputError names every problem's JSON path.");
  m.def("parse_scenario", &api::parseScenario, py::arg("text"), py::arg("base_dir") = ".",
        "The same from JSON text; a vehicle file it names is looked for in base_dir.");

  py::class_<api::ParameterDescription>(m, "Parameter")
      .def_readonly("name", &api::ParameterDescription::name)
      .def_property_readonly("type", [](const api::ParameterDescription& p) { return typeName(p.type); })
      .def_readonly("min", &api::ParameterDescription::min)
      .def_readonly("max", &api::ParameterDescription::max)
      .def_readonly("default", &api::ParameterDescription::default_value)
      .def_readonly("choices", &api::ParameterDescription::choices)
      .def_readonly("help", &api::ParameterDescription::help)
      .def("__repr__", [](const api::ParameterDescription& p) {
        return "<pdm.Parameter " + p.name + "=" + p.default_value + ">";
      });
  py::class_<api::PlannerDescription>(m, "Planner")
      .def_readonly("name", &api::PlannerDescription::name)
      .def_readonly("title", &api::PlannerDescription::title)
      .def_readonly("description", &api::PlannerDescription::description)
      .def_readonly("anytime", &api::PlannerDescription::anytime)
      .def_readonly("deterministic", &api::PlannerDescription::deterministic)
      .def_readonly("exact", &api::PlannerDescription::exact)
      .def_readonly("parameters", &api::PlannerDescription::parameters)
      .def("__repr__", [](const api::PlannerDescription& p) { return "<pdm.Planner " + p.name + ">"; });
  m.def("planners", &api::planners, "Every planner with its parameters, as `pdm plan --list-planners`.");
  m.def("default_planner", &api::defaultPlanner, "The planner plan() uses when none is named.");
}

}  // namespace pdm::python
