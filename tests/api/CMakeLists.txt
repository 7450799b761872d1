# SPDX-License-Identifier: GPL-3.0-or-later
# The public API as a user sees it: these suites include only <pdm/...> and link only PdmCore::core (the shared
# library), so a symbol the library does not export, or a public header that needs an internal one, fails
# here. Where a report has a command-line twin they compare with the pdm binary's JSON.
file(GLOB PDM_API_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(pdm_api_tests ${PDM_API_TEST_SOURCES})
target_link_libraries(pdm_api_tests PRIVATE PdmCore::core nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(pdm_api_tests PRIVATE PDM_BINARY="$<TARGET_FILE:pdm>" PDM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(pdm_api_tests pdm)
gtest_discover_tests(pdm_api_tests PROPERTIES LABELS api DISCOVERY_TIMEOUT 60)
