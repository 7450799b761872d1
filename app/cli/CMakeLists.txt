# SPDX-License-Identifier: GPL-3.0-or-later
# pdm: the command line (core + CLI11). One file per subcommand: app/cli/*_command.cpp. Only the figures of
# `pdm bench` use the plot widget (rendered offscreen), so pdm links pdm_widgets when the GUI is built.
file(GLOB PDM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(pdm ${PDM_CLI_SOURCES})
target_link_libraries(pdm PRIVATE pdm_core pdm_version CLI11::CLI11)
pdm_unity_build(pdm)
# PDM_SOURCE_DIR/scenarios: where `pdm bench` finds the paper's scenarios by default; in a package (the data
# installed, PDM_INSTALLED_DATA_ONLY) that is the installed copy, never the tree the binary was built from.
if(PDM_INSTALLED_DATA_ONLY)
  target_compile_definitions(pdm PRIVATE PDM_SOURCE_DIR="${CMAKE_INSTALL_PREFIX}/share/pdm-station")
else()
  target_compile_definitions(pdm PRIVATE PDM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
if(PDM_BUILD_GUI)
  target_link_libraries(pdm PRIVATE pdm_widgets)
  target_compile_definitions(pdm PRIVATE PDM_HAVE_FIGURES)
endif()
install(TARGETS pdm RUNTIME DESTINATION bin)
