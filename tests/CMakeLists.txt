# SPDX-License-Identifier: GPL-3.0-or-later
include(GoogleTest)

# Unit and integration tests of the Qt-free core: tests/core/**/*_test.cpp.
file(GLOB_RECURSE PDM_CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*_test.cpp)
add_executable(pdm_core_tests ${PDM_CORE_TEST_SOURCES})
target_link_libraries(pdm_core_tests PRIVATE pdm_core GTest::gtest_main)
pdm_unity_build(pdm_core_tests)
target_include_directories(pdm_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/core)
target_compile_definitions(pdm_core_tests PRIVATE
  PDM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PDM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(pdm_core_tests PROPERTIES LABELS core DISCOVERY_TIMEOUT 60)

# End-to-end tests that run the pdm binary: tests/cli/*_test.cpp.
file(GLOB PDM_CLI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*_test.cpp)
if(PDM_CLI_TEST_SOURCES)
  add_executable(pdm_cli_tests ${PDM_CLI_TEST_SOURCES})
  target_link_libraries(pdm_cli_tests PRIVATE pdm_core pdm_version GTest::gtest_main)
  pdm_unity_build(pdm_cli_tests)
  target_compile_definitions(pdm_cli_tests PRIVATE
    PDM_BINARY="$<TARGET_FILE:pdm>" PDM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PDM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  add_dependencies(pdm_cli_tests pdm)
  if(PDM_BUILD_GUI)
    target_compile_definitions(pdm_cli_tests PRIVATE PDM_HAVE_FIGURES)   # pdm bench draws its PNGs
  endif()
  gtest_discover_tests(pdm_cli_tests PROPERTIES LABELS cli DISCOVERY_TIMEOUT 60)
endif()

# The public API from outside: gtest suites linking only PdmCore::core (tests/api/), and the embed example
# built against an install (tests/embed/).
add_subdirectory(api)
add_subdirectory(embed)
