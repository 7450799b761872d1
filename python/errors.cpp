// SPDX-License-Identifier: GPL-3.0-or-later
#include "errors.h"

#include "pdm/error.h"

namespace pdm::python {
namespace {

namespace py = pybind11;

// New exception classes are module attributes; the translator finds them there (they live as long as it).
PyObject* g_error = nullptr;
PyObject* g_configuration = nullptr;
PyObject* g_input = nullptr;
PyObject* g_file = nullptr;
PyObject* g_cancelled = nullptr;

PyObject* newException(py::module_& m, const char* name, py::tuple bases, const char* doc) {
  const std::string qualified = std::string("pdm.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases.ptr(), nullptr);
  if (!type) throw py::error_already_set();
  m.add_object(name, py::handle(type));
  return type;
}

void raise(PyObject* type, const Error& e, py::object extra_issues = py::none()) {
  py::object instance = py::reinterpret_borrow<py::object>(type)(py::str(e.what()));
  instance.attr("where") = py::str(e.where());
  if (!extra_issues.is_none()) instance.attr("issues") = extra_issues;
  PyErr_SetObject(type, instance.ptr());
}

}  // namespace

void registerErrors(py::module_& m) {
  g_error = newException(m, "Error", py::make_tuple(py::handle(PyExc_Exception)),
                         "Base of every error of pdm; `where` names the option, JSON pointer or file.");
  auto base = py::handle(g_error);
  g_configuration = newException(m, "ConfigurationError", py::make_tuple(base, py::handle(PyExc_ValueError)),
                                 "An option or planner parameter breaks its rule; `where` is its name.");
  g_input = newException(m, "InputError", py::make_tuple(base, py::handle(PyExc_ValueError)),
                         "A scenario file is not valid; `issues` lists (JSON pointer, rule) pairs.");
  g_file = newException(m, "FileError", py::make_tuple(base, py::handle(PyExc_OSError)),
                        "A file cannot be read or written; `where` is its path.");
  g_cancelled =
      newException(m, "Cancelled", py::make_tuple(base), "The work was cancelled before it had a result.");
  py::register_exception_translator([](std::exception_ptr p) {
    if (!p) return;
    try {
      std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::list issues;
      for (const InputIssue& i : e.issues()) issues.append(py::make_tuple(i.path, i.message));
      raise(g_input, e, issues);
    } catch (const ConfigurationError& e) {
      raise(g_configuration, e);
    } catch (const FileError& e) {
      raise(g_file, e);
    } catch (const Cancelled& e) {
      raise(g_cancelled, e);
    }
  });
}

}  // namespace pdm::python
