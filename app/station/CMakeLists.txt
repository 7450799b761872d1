# SPDX-License-Identifier: GPL-3.0-or-later
# pdm-station: the desktop application. Everything but main.cpp goes into pdm_station_lib so the widget
# tests can drive the document, the undo commands and the planner runner directly.
file(GLOB PDM_STATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
list(REMOVE_ITEM PDM_STATION_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(pdm_station_lib STATIC ${PDM_STATION_SOURCES} ${PROJECT_SOURCE_DIR}/resources/station.qrc)
set_target_properties(pdm_station_lib PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(pdm_station_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pdm_station_lib PUBLIC pdm_widgets pdm_core pdm_version Qt6::Widgets Qt6::Svg)
target_compile_definitions(pdm_station_lib PRIVATE
  PDM_INSTALLED_SCENARIOS_DIR="${CMAKE_INSTALL_PREFIX}/share/pdm-station/scenarios")
if(NOT PDM_INSTALLED_DATA_ONLY)   # a package's binary never looks into the tree it was built from
  target_compile_definitions(pdm_station_lib PRIVATE PDM_SOURCE_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/scenarios")
endif()

add_executable(pdm-station ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
target_link_libraries(pdm-station PRIVATE pdm_station_lib)
install(TARGETS pdm-station RUNTIME DESTINATION bin)
