# SPDX-License-Identifier: GPL-3.0-or-later
# One fuzz target per file reader (tests/fuzz/*_fuzz.cpp, each an LLVMFuzzerTestOneInput). With -DPDM_FUZZ=ON
# (the `fuzz` preset, clang) each becomes a libFuzzer program fuzz_NAME plus fuzz_NAME.seeds, the seed
# directories tools/fuzz.sh hands it; otherwise (gcc, the regular suite) each becomes a ctest test
# fuzz_replay.NAME that feeds it every file of the same directories. Seeds of a target: the repository
# folders named below, corpus/NAME (more seeds: drop files there) and regressions/NAME (every crash, hang
# or leak input fuzzing found, kept as a test).
if(PDM_FUZZ)
  add_custom_target(pdm_fuzzers)
endif()

function(pdm_fuzz_target name)
  set(dirs ${ARGN} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  set(source ${CMAKE_CURRENT_SOURCE_DIR}/${name}_fuzz.cpp)
  if(PDM_FUZZ)
    set(target fuzz_${name})
    add_executable(${target} ${source})
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    list(JOIN dirs "\n" lines)
    file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${target}.seeds "${lines}\n")
    add_dependencies(pdm_fuzzers ${target})
  else()
    set(target fuzz_replay_${name})
    add_executable(${target} ${source} ${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cpp)
    add_test(NAME fuzz_replay.${name} COMMAND ${target} ${dirs})
    set_tests_properties(fuzz_replay.${name} PROPERTIES LABELS fuzz TIMEOUT 120)
  endif()
  target_link_libraries(${target} PRIVATE pdm_core)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE PDM_FUZZ_BASE_DIR="${PROJECT_SOURCE_DIR}/tests/data/io")
endfunction()

pdm_fuzz_target(scenario ${PROJECT_SOURCE_DIR}/scenarios ${PROJECT_SOURCE_DIR}/tests/data/io)
pdm_fuzz_target(vehicle ${PROJECT_SOURCE_DIR}/scenarios/vehicles ${PROJECT_SOURCE_DIR}/tests/data/io/vehicles)
pdm_fuzz_target(plan)
pdm_fuzz_target(waypoints)
