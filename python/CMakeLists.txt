# SPDX-License-Identifier: GPL-3.0-or-later
# The Python module `pdm` (pybind11; docs/python.md): a pdm.cpython-*.so in the build's python/ folder, over the
# public C++ API only (include/pdm/, the shared library PdmCore::core). Its pytest suite runs as the ctest
# test python.pytest. Installed for Debian's python3 (component `python`, the package python3-pdm).
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)

file(GLOB PDM_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pybind11_add_module(pdm_python MODULE ${PDM_PYTHON_SOURCES})
target_link_libraries(pdm_python PRIVATE PdmCore::core)
set_target_properties(pdm_python PROPERTIES OUTPUT_NAME pdm LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)

# Debian installs python3 modules in /usr/lib/python3/dist-packages (a ABI-tagged file name keeps each python3
# version apart).
set(PDM_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING "Where the Python module is installed (relative to the prefix)")
install(TARGETS pdm_python LIBRARY DESTINATION ${PDM_PYTHON_INSTALL_DIR} COMPONENT python)

if(PDM_BUILD_TESTS)
  add_test(NAME python.pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.pytest PROPERTIES LABELS python TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PDM_SOURCE_DIR=${PROJECT_SOURCE_DIR};PDM_BINARY=$<TARGET_FILE:pdm>")
endif()
