# SPDX-License-Identifier: GPL-3.0-or-later
# pdm-calibrate: the re-runnable calibration study of docs/calibration.md.
add_executable(pdm_calibrate calibrate_main.cpp)
set_target_properties(pdm_calibrate PROPERTIES OUTPUT_NAME pdm-calibrate)
target_link_libraries(pdm_calibrate PRIVATE pdm_core)
target_compile_definitions(pdm_calibrate PRIVATE PDM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
