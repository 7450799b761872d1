# SPDX-License-Identifier: GPL-3.0-or-later
# Google Benchmark programs (reported, never asserted): bench/*_bench.cpp.
file(GLOB PDM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
if(PDM_BENCH_SOURCES)
  add_executable(pdm_benchmarks ${PDM_BENCH_SOURCES})
  target_link_libraries(pdm_benchmarks PRIVATE pdm_core benchmark::benchmark_main)
  target_compile_definitions(pdm_benchmarks PRIVATE PDM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
