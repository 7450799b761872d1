// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The Python exceptions of the module, one per pdm::Error kind, each also a built-in one so that generic
// handlers catch them: pdm.Error (the base), pdm.ConfigurationError and pdm.InputError (ValueError),
// pdm.FileError (OSError), pdm.Cancelled. Each carries `where` (the option, JSON pointer or path); InputError
// also `issues`, a list of (pointer, rule) pairs. The message is the C++ what(): it names the JSON path.
#include <pybind11/pybind11.h>

namespace pdm::python {

void registerErrors(pybind11::module_& m);

}  // namespace pdm::python
