# SPDX-License-Identifier: GPL-3.0-or-later
# embed.example: installs the build into a temporary prefix, builds examples/embed against it as a stranger's
# project would (find_package(PdmCore CONFIG)), and checks that pdm-embed-example prints what `pdm plan --json`
# prints (wall_s aside) on scenarios/paper-10wp.json.
add_test(NAME embed.example
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/embed_example -DPDM=$<TARGET_FILE:pdm>
                 -DCXX=${CMAKE_CXX_COMPILER} -DGENERATOR=${CMAKE_GENERATOR}
                 "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}" "-DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_example_test.cmake)
set_tests_properties(embed.example PROPERTIES LABELS embed TIMEOUT 600)
