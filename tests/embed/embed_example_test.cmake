# SPDX-License-Identifier: GPL-3.0-or-later
# cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DPDM=... -DCXX=... -DGENERATOR=... [-DCXX_FLAGS=...]
#       [-DLINKER_FLAGS=...] -P embed_example_test.cmake
# (tests/embed/CMakeLists.txt). Fails with a message naming the step.
cmake_minimum_required(VERSION 3.25)
set(prefix ${WORK_DIR}/prefix)
set(build ${WORK_DIR}/build)
file(REMOVE_RECURSE ${WORK_DIR})

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(run_out "${out}" PARENT_SCOPE)
endfunction()

# 1. The install: the public headers, the shared library and the CMake package, no internal header.
run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(f include/pdm/pdm.h lib/cmake/PdmCore/PdmCoreConfig.cmake lib/cmake/PdmCore/PdmCoreConfigVersion.cmake)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "the install has no ${f}")
  endif()
endforeach()
file(GLOB libs ${prefix}/lib/libpdmcore.so*)
if(NOT libs)
  message(FATAL_ERROR "the install has no lib/libpdmcore.so*")
endif()
file(GLOB top RELATIVE ${prefix}/include ${prefix}/include/*)
if(NOT top STREQUAL "pdm")
  message(FATAL_ERROR "include/ holds more than pdm/: ${top}")
endif()
file(GLOB_RECURSE headers RELATIVE ${prefix}/include/pdm ${prefix}/include/pdm/*)
foreach(h ${headers})
  if(NOT EXISTS ${SOURCE_DIR}/include/pdm/${h})
    message(FATAL_ERROR "include/pdm/${h} is not a public header of include/pdm/")
  endif()
endforeach()

# 2. A stranger's project: only the installed prefix, nothing of the source tree or the build.
run("configure examples/embed" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/embed -B ${build} -G ${GENERATOR}
    -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release
    # the build's own flags, so that a sanitizer build (asan, tsan) links its example with the same runtime
    "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${LINKER_FLAGS}")
run("build examples/embed" ${CMAKE_COMMAND} --build ${build})

# 3. Its JSON against the command line's, wall_s aside (the planner's own time differs run to run).
set(scenario ${SOURCE_DIR}/scenarios/paper-10wp.json)
run("pdm-embed-example" ${build}/pdm-embed-example ${scenario})
set(embedded "${run_out}")
run("pdm plan --json" ${PDM} plan ${scenario} --json)
set(cli "${run_out}")
foreach(name embedded cli)
  string(JSON ${name} REMOVE "${${name}}" wall_s)
endforeach()
string(JSON same EQUAL "${embedded}" "${cli}")
if(NOT same)
  message(FATAL_ERROR "pdm-embed-example and pdm plan --json differ:\n${embedded}\n---\n${cli}")
endif()
string(JSON status GET "${cli}" status)
string(JSON route GET "${cli}" route)
message(STATUS "pdm-embed-example prints what pdm plan --json prints: ${status}, route ${route}")
