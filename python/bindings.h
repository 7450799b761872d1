// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The parts of the module `pdm`, one function per area, called by module.cpp in this order.
#include <pybind11/pybind11.h>

#include <map>
#include <string>

#include "pdm/values.h"

namespace pdm::python {

void bindScenario(pybind11::module_& m);
void bindPlan(pybind11::module_& m);
void bindFlight(pybind11::module_& m);   // simulate, fly
void bindPredict(pybind11::module_& m);  // predict, battery

// A params dict of Python values as the NAME -> VALUE text `--param` takes: True/False as true/false, numbers
// in their shortest round-trip form, strings as they are.
[[nodiscard]] std::map<std::string, std::string> paramText(const pybind11::dict& params);

// A point of no return as Python sees it: None for never, {"always": True}, or
// {"t_s", "x_m", "y_m"}; one form for fly's report and predict's result.
[[nodiscard]] pybind11::object noReturnObject(const api::PointOfNoReturn& p);

}  // namespace pdm::python
