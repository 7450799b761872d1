# SPDX-License-Identifier: GPL-3.0-or-later
# The embeddable core (docs/api.md): the shared library libpdmcore, made of the whole of pdm_core (whose
# hidden visibility leaves only the PDM_API symbols of include/pdm/ exported), and its installed CMake package
#   include/pdm/*.h                              the public headers, umbrella <pdm/pdm.h>
#   lib/<multiarch>/libpdmcore.so.SOVERSION      component `lib` (the Debian package libpdmcore<SOVERSION>)
#   lib/<multiarch>/libpdmcore.so, cmake/PdmCore component `dev` (libpdmcore-dev)
# find_package(PdmCore CONFIG) gives the imported target PdmCore::core (C++20, the include directory).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# Each 0.x release may change the ABI (the public structs are plain values), so the SONAME carries
# MAJOR.MINOR until 1.0; from 1.0 on, MAJOR alone.
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(PDM_SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
else()
  set(PDM_SOVERSION ${PROJECT_VERSION_MAJOR})
endif()
set(PDM_LIB_PACKAGE libpdmcore${PDM_SOVERSION} CACHE INTERNAL "Debian package of the shared library")

# A shared library needs a source of its own; everything else is pdm_core, linked whole.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/pdmcore_shared.cpp
     "// The shared library libpdmcore is pdm_core linked whole (cmake/PdmCorePackage.cmake).\n")
add_library(pdm_core_shared SHARED ${CMAKE_CURRENT_BINARY_DIR}/pdmcore_shared.cpp)
add_library(PdmCore::core ALIAS pdm_core_shared)
target_link_libraries(pdm_core_shared PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,pdm_core>")
target_link_options(pdm_core_shared PRIVATE -Wl,--no-undefined)
target_include_directories(pdm_core_shared INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                     $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(pdm_core_shared INTERFACE cxx_std_20)
set_target_properties(pdm_core_shared PROPERTIES
  OUTPUT_NAME pdmcore VERSION ${PROJECT_VERSION} SOVERSION ${PDM_SOVERSION} EXPORT_NAME core
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

install(TARGETS pdm_core_shared EXPORT PdmCoreTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT lib NAMELINK_COMPONENT dev)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/pdm DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev
        FILES_MATCHING PATTERN "*.h")
set(pdm_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/PdmCore)
install(EXPORT PdmCoreTargets NAMESPACE PdmCore:: DESTINATION ${pdm_cmake_dir} COMPONENT dev)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/PdmCoreConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/PdmCoreConfig.cmake INSTALL_DESTINATION ${pdm_cmake_dir})
# Before 1.0 a minor release may break the API; after it, any release of the same major keeps it.
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(pdm_compatibility SameMinorVersion)
else()
  set(pdm_compatibility SameMajorVersion)
endif()
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/PdmCoreConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY ${pdm_compatibility})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/PdmCoreConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/PdmCoreConfigVersion.cmake
        DESTINATION ${pdm_cmake_dir} COMPONENT dev)
# The example a stranger starts from, where Debian keeps a -dev package's examples.
install(FILES ${PROJECT_SOURCE_DIR}/examples/embed/CMakeLists.txt ${PROJECT_SOURCE_DIR}/examples/embed/main.cpp
        DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/libpdmcore-dev/examples/embed COMPONENT dev)
