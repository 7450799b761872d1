# SPDX-License-Identifier: GPL-3.0-or-later
# pdm_version: an interface target whose users include "pdm_version.h" (PDM_VERSION_STRING, the CMake project
# version plus `git describe` of a checkout). The header is regenerated on every build, not only at configure
# time, so a binary built after a commit names that commit.
set(PDM_VERSION_HEADER ${PROJECT_BINARY_DIR}/generated/pdm_version.h)
add_custom_target(pdm_version_header
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUT=${PDM_VERSION_HEADER} -P ${PROJECT_SOURCE_DIR}/cmake/WriteVersion.cmake
  BYPRODUCTS ${PDM_VERSION_HEADER}
  VERBATIM)
add_library(pdm_version INTERFACE)
target_include_directories(pdm_version INTERFACE ${PROJECT_BINARY_DIR}/generated)
add_dependencies(pdm_version pdm_version_header)
