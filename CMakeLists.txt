# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.25)
project(pdm_station VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Prognostic decision making ground station for UAV mission replanning")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(PDM_BUILD_TESTS "Build the test suite" ON)
option(PDM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# The desktop application and the figures of `pdm bench` need Qt 6 and QCustomPlot; -DPDM_BUILD_GUI=OFF
# builds the Qt-free core, the command line (tables without figures) and their tests only.
option(PDM_BUILD_GUI "Build the Qt 6 widgets and the pdm-station desktop application" ON)
# The `fuzz` preset (clang): libFuzzer programs of the file readers instead of their replay tests (tests/fuzz).
option(PDM_FUZZ "Build the libFuzzer targets (clang) instead of their replay tests" OFF)
# The `package` preset: the programs find their bundled data only where it is installed (no source paths).
option(PDM_INSTALLED_DATA_ONLY "Programs look for bundled data only under the install prefix" OFF)
# The Python module `pdm` (pybind11, docs/python.md), over the shared library libpdmcore.
option(PDM_BUILD_PYTHON "Build the Python module pdm" ON)
# Debian's interpreter, whose python3-numpy and python3-pytest packaging/install-deps.sh installs (a pyenv or
# virtualenv python3 earlier on PATH may lack them); -DPython3_EXECUTABLE=... chooses another.
if(PDM_BUILD_PYTHON AND NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()

add_compile_options(-Wall -Wextra -Wpedantic)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
if(PDM_BUILD_GUI)
  # Qt and QCustomPlot reach widgets/ and app/station only; pdm_core stays Qt-free (checked below).
  find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Gui PrintSupport Svg Test)
  find_package(QCustomPlotQt6 REQUIRED)
endif()

include(cmake/UnityBuild.cmake)       # pdm_unity_build(): the tests and the CLI in batches
include(cmake/Version.cmake)        # pdm_version: "pdm_version.h" for --version and About
add_subdirectory(core)
add_subdirectory(app/cli)
if(PDM_BUILD_GUI)
  add_subdirectory(widgets)
  add_subdirectory(app/station)
  add_subdirectory(tools/icon_render)
  add_subdirectory(packaging)       # install rules of the data, docs, icons, man pages; CPack DEB
endif()
add_subdirectory(tools/calibrate)

if(PDM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
  if(PDM_BUILD_GUI)
    add_subdirectory(tests/widgets)   # QtTest, offscreen; CTest label "widgets"
  endif()
endif()
if(PDM_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(PDM_BUILD_TESTS OR PDM_FUZZ)
  add_subdirectory(tests/fuzz)        # fuzz targets, or their replay tests (CTest label "fuzz")
endif()
if(PDM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# The core stays Qt-free: checked once every target is known.
include(cmake/NoQtInCore.cmake)
pdm_assert_no_qt(pdm_core)
