# SPDX-License-Identifier: GPL-3.0-or-later
# pdm: the command line (core + CLI11). One file per subcommand: app/cli/*_command.cpp.
file(GLOB PDM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(pdm ${PDM_CLI_SOURCES})
target_link_libraries(pdm PRIVATE pdm_core CLI11::CLI11)
install(TARGETS pdm RUNTIME DESTINATION bin)
