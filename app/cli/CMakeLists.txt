# SPDX-License-Identifier: GPL-3.0-or-later
# pdm: the command line (core + CLI11). One file per subcommand: app/cli/*_command.cpp. Only the figures of
# `pdm bench` use the plot widget (rendered offscreen), so pdm links pdm_widgets when the GUI is built.
file(GLOB PDM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(pdm ${PDM_CLI_SOURCES})
target_link_libraries(pdm PRIVATE pdm_core CLI11::CLI11)
target_compile_definitions(pdm PRIVATE PDM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(PDM_BUILD_GUI)
  target_link_libraries(pdm PRIVATE pdm_widgets)
  target_compile_definitions(pdm PRIVATE PDM_HAVE_FIGURES)
endif()
install(TARGETS pdm RUNTIME DESTINATION bin)
