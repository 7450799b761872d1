# SPDX-License-Identifier: GPL-3.0-or-later
# pdm_core: the Qt-free library (model, simulator, planners, file formats).
file(GLOB_RECURSE PDM_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

# Bundled vehicles are compiled in, so a scenario copied anywhere still finds them.
include(${PROJECT_SOURCE_DIR}/cmake/EmbedVehicles.cmake)
pdm_embed_vehicles(${PROJECT_SOURCE_DIR}/scenarios/vehicles ${CMAKE_CURRENT_BINARY_DIR}/bundled_vehicles_data.cpp)

# GeographicLib, used by core/io/geodesy.cpp only. Debian ships no CMake config for it, only this find-module.
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
# Boost.Math (header-only): the Clopper-Pearson bounds of core/uncertainty/sample_statistics.cpp.
find_package(Boost 1.74 REQUIRED)
# Ceres Solver: the battery fit's least squares, used by core/identification/least_squares.cpp only.
find_package(Ceres 2.1 REQUIRED)

add_library(pdm_core STATIC ${PDM_CORE_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/bundled_vehicles_data.cpp)
# core/ holds the internal headers; include/ the public ones (<pdm/...>), which core/ may include.
target_include_directories(pdm_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(pdm_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunlinsoldense SUNDIALS::sunmatrixdense
          ${GeographicLib_LIBRARIES} Boost::headers Ceres::ceres)
target_include_directories(pdm_core PRIVATE ${GeographicLib_INCLUDE_DIRS})
# Hidden visibility: of the core, the shared library libpdmcore exports only what the public headers mark
# PDM_API (include/pdm/export.h); the programs link this static library and see everything.
set_target_properties(pdm_core PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
                                          VISIBILITY_INLINES_HIDDEN ON)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/api/version.cpp PROPERTIES
                            COMPILE_DEFINITIONS PDM_PROJECT_VERSION="${PROJECT_VERSION}")

# The embeddable core: libpdmcore (target PdmCore::core), its public headers and CMake package (docs/api.md).
include(${PROJECT_SOURCE_DIR}/cmake/PdmCorePackage.cmake)
