# SPDX-License-Identifier: GPL-3.0-or-later
# pdm_widgets: the Qt 6 widgets of the station (map, tables, panels, plots). They never start threads and
# never own the scenario: they show snapshots and emit intents. QCustomPlot stays private to this library
# (only time_series_plot.cpp includes it), so users such as `pdm bench` link pdm_widgets alone.
file(GLOB PDM_WIDGETS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(pdm_widgets STATIC ${PDM_WIDGETS_SOURCES})
set_target_properties(pdm_widgets PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
target_include_directories(pdm_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pdm_widgets
  PUBLIC pdm_core Qt6::Widgets Qt6::Gui
  PRIVATE QCustomPlotQt6::QCustomPlotQt6 Qt6::PrintSupport)
