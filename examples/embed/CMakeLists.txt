# SPDX-License-Identifier: GPL-3.0-or-later
# A stand-alone project that uses the installed PDM Station core (docs/api.md):
#   cmake -S examples/embed -B build-embed -DCMAKE_PREFIX_PATH=/usr   # or wherever it is installed
#   cmake --build build-embed && build-embed/pdm-embed-example scenarios/paper-10wp.json
cmake_minimum_required(VERSION 3.25)
project(pdm_embed_example LANGUAGES CXX)

find_package(PdmCore 0.1 CONFIG REQUIRED)
add_executable(pdm-embed-example main.cpp)
target_link_libraries(pdm-embed-example PRIVATE PdmCore::core)
