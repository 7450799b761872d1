# SPDX-License-Identifier: GPL-3.0-or-later
# QtTest suites of the widgets and the station (one executable per *_test.cpp), run offscreen by CTest
# under the label "widgets". PDM_SCREENSHOT_DIR, when set, keeps the rendered screenshots for a look.
file(GLOB PDM_WIDGET_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(source IN LISTS PDM_WIDGET_TEST_SOURCES)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source} ${CMAKE_CURRENT_SOURCE_DIR}/widget_test_support.h)
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE pdm_station_lib Qt6::Test)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE PDM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             PDM_STATION_BINARY="$<TARGET_FILE:pdm-station>")
  add_dependencies(${name} pdm-station)
  add_test(NAME widgets.${name} COMMAND ${name})
  set_tests_properties(widgets.${name} PROPERTIES LABELS widgets TIMEOUT 300
                       ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QT_QUICK_BACKEND=software")
endforeach()
