# SPDX-License-Identifier: GPL-3.0-or-later
# Unity builds for the targets of many small sources that each parse the same heavy headers (GoogleTest,
# nlohmann/json, CLI11): the tests and the command line compile in batches of 8 sources, about 40 % less
# compile time on a cold build, most of a CI run (docs/development.md, "Build time"). Sources of one target
# must then not define the same name at file scope, even in anonymous namespaces.
# -DPDM_UNITY_BUILD=OFF compiles every source alone (quicker rebuilds after editing one test).
option(PDM_UNITY_BUILD "Compile the tests and the command line in batches of 8 sources" ON)

function(pdm_unity_build target)
  if(PDM_UNITY_BUILD)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  endif()
endfunction()
