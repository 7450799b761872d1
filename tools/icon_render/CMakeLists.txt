# SPDX-License-Identifier: GPL-3.0-or-later
# pdm-icon-render: a build-time helper (not installed) that renders the SVG icon into the hicolor PNG sizes.
add_executable(pdm-icon-render ${CMAKE_CURRENT_SOURCE_DIR}/icon_render_main.cpp)
target_link_libraries(pdm-icon-render PRIVATE Qt6::Gui Qt6::Svg)
