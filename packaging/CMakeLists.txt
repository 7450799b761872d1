# SPDX-License-Identifier: GPL-3.0-or-later
# What `cmake --install` puts beside the two programs (their install(TARGETS) rules live with them), and the
# CPack DEB package built from it (tools/package.sh; docs/packaging.md):
#   share/applications, share/metainfo        the desktop entry and its AppStream metainfo
#   share/icons/hicolor/{scalable,NxN}/apps    the SVG icon and PNGs rendered from it at build time
#   share/pdm-station/{scenarios,vehicles}     the bundled scenarios and vehicle files
#   share/man/man1/{pdm,pdm-station}.1.gz      made by help2man from --help (PDM_MAN_PAGES)
#   share/doc/pdm-station                      README, docs/, copyright, changelog
# and, beside them, the packages of the embeddable core (cmake/PdmCorePackage.cmake, python/): the shared library
# (component lib), its headers and CMake package (dev) and the Python module (python), each with its own
# share/doc/PACKAGE/{copyright,changelog.gz}.
include(GNUInstallDirs)
set(PDM_DOC_DIR ${CMAKE_INSTALL_DATADIR}/doc/pdm-station)   # the package name (the project is pdm_station)
set(pdm_out ${CMAKE_CURRENT_BINARY_DIR})
# The address the repository's commits are made under; a distributor sets their own.
set(PDM_PACKAGE_MAINTAINER "PDM Station maintainers <maintainers@users.noreply.pdmstation.example>"
    CACHE STRING "Maintainer field of the .deb")

install(FILES pdm-station.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES io.github.pdm_station.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
# Software centres show the newest <release>: it must be this version (add one when the version changes).
file(READ io.github.pdm_station.metainfo.xml pdm_metainfo)
if(NOT pdm_metainfo MATCHES "<release version=\"${PROJECT_VERSION}\"")
  message(FATAL_ERROR "packaging/io.github.pdm_station.metainfo.xml has no <release version=\"${PROJECT_VERSION}\">")
endif()

# Icons: one SVG in git, the PNG sizes the hicolor theme lists for applications rendered from it.
set(pdm_icon_svg ${PROJECT_SOURCE_DIR}/resources/icons/pdm-station.svg)
install(FILES ${pdm_icon_svg} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
set(pdm_icon_pngs "")
foreach(size 16 22 24 32 48 64 128 256)
  set(png ${pdm_out}/icons/${size}x${size}/pdm-station.png)
  add_custom_command(OUTPUT ${png}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${pdm_out}/icons/${size}x${size}
    COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen $<TARGET_FILE:pdm-icon-render> ${pdm_icon_svg} ${png} ${size}
    DEPENDS pdm-icon-render ${pdm_icon_svg} VERBATIM)
  list(APPEND pdm_icon_pngs ${png})
  install(FILES ${png} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
endforeach()
add_custom_target(pdm_icons ALL DEPENDS ${pdm_icon_pngs})

# Bundled data: every scenario and vehicle of the repository (the station opens scenarios/paper-10wp.json
# when started without a file; app/station/default_scenario.cpp).
file(GLOB pdm_scenarios CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.json)
file(GLOB pdm_vehicles CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/vehicles/*.json)
install(FILES ${pdm_scenarios} DESTINATION ${CMAKE_INSTALL_DATADIR}/pdm-station/scenarios)
install(FILES ${pdm_vehicles} DESTINATION ${CMAKE_INSTALL_DATADIR}/pdm-station/vehicles)

# Documentation; README's links (docs/...) keep working inside the doc directory.
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${PDM_DOC_DIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs DESTINATION ${PDM_DOC_DIR} FILES_MATCHING PATTERN "*.md" PATTERN "*.png")
install(FILES copyright DESTINATION ${PDM_DOC_DIR})
# Debian wants the changelog of a native package as changelog.gz, compressed without a time stamp (-n);
# its version is the project's.
find_program(PDM_GZIP gzip REQUIRED)
configure_file(changelog.in ${pdm_out}/changelog @ONLY)
add_custom_command(OUTPUT ${pdm_out}/changelog.gz
  COMMAND ${PDM_GZIP} -9nkf ${pdm_out}/changelog
  DEPENDS ${pdm_out}/changelog VERBATIM)
add_custom_target(pdm_changelog ALL DEPENDS ${pdm_out}/changelog.gz)
install(FILES ${pdm_out}/changelog.gz DESTINATION ${PDM_DOC_DIR})
# Every binary package carries the copyright and changelog of the source it is built from.
set(pdm_core_packages lib ${PDM_LIB_PACKAGE} dev libpdmcore-dev)
if(PDM_BUILD_PYTHON)
  list(APPEND pdm_core_packages python python3-pdm)
endif()
while(pdm_core_packages)
  list(POP_FRONT pdm_core_packages component package)
  install(FILES copyright ${pdm_out}/changelog.gz DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/${package}
          COMPONENT ${component})
endwhile()

# Man pages from the programs' own --help and --version, so they never drift from the options.
# AUTO: when help2man is installed; ON (tools/package.sh): required.
set(PDM_MAN_PAGES AUTO CACHE STRING "Generate man pages with help2man: ON, OFF or AUTO")
if(PDM_MAN_PAGES STREQUAL "ON")
  find_program(PDM_HELP2MAN help2man REQUIRED)
elseif(PDM_MAN_PAGES STREQUAL "AUTO")
  find_program(PDM_HELP2MAN help2man)
endif()
if(PDM_HELP2MAN AND NOT PDM_MAN_PAGES STREQUAL "OFF")
  set(pdm_man_pages "")
  foreach(program pdm pdm-station)
    if(program STREQUAL "pdm")
      set(what "prognostic decision making for UAV mission replanning (command line)")
    else()
      set(what "prognostic decision making ground station for UAV mission replanning")
    endif()
    set(man ${pdm_out}/man/${program}.1)
    add_custom_command(OUTPUT ${man}.gz
      COMMAND ${CMAKE_COMMAND} -E make_directory ${pdm_out}/man
      COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen
              ${PDM_HELP2MAN} --no-info --no-discard-stderr --section=1 --name=${what}
              --include=${CMAKE_CURRENT_SOURCE_DIR}/man-see-also.h2m --output=${man} $<TARGET_FILE:${program}>
      COMMAND ${PDM_GZIP} -9nf ${man}
      DEPENDS ${program} ${CMAKE_CURRENT_SOURCE_DIR}/man-see-also.h2m VERBATIM)
    list(APPEND pdm_man_pages ${man}.gz)
    install(FILES ${man}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  endforeach()
  add_custom_target(pdm_man_pages ALL DEPENDS ${pdm_man_pages})
endif()

# --- the Debian packages --------------------------------------------------------------------------------
# One per component, as Debian names them (docs/packaging.md): pdm-station (the programs and their data: the
# component of every install rule that names none), PDM_LIB_PACKAGE (the shared library, named after its
# SONAME), libpdmcore-dev (headers, the .so link, the CMake package) and python3-pdm (the module).
set(CPACK_GENERATOR DEB)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_PACKAGE_NAME pdm-station)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "PDM Station developers")
set(CPACK_PACKAGE_CONTACT "${PDM_PACKAGE_MAINTAINER}")
# CPack puts CPACK_PACKAGE_DESCRIPTION_SUMMARY before every package's description unless it is its default
# text; each package below writes its own summary as the first line of its description instead.
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${CMAKE_PROJECT_NAME} built using CMake")
# Debian's extended descriptions (CPack indents each line; an empty line becomes a paragraph break " ."): what
# it does, for whom; lines of at most 80 characters.
set(pdm_about "PDM Station implements prognostic decision making for unmanned aircraft: after
an in-flight motor fault is diagnosed it predicts how the battery, the motor
temperatures and the energy and health indices evolve along candidate routes,
and replans the mission to collect the most reward while still bringing the
aircraft home.")
set(CPACK_DEBIAN_UNSPECIFIED_PACKAGE_NAME pdm-station)
set(CPACK_DEBIAN_UNSPECIFIED_DESCRIPTION "ground station for UAV mission replanning after a motor fault
${pdm_about}

The package holds the desktop application pdm-station (map and table editing
with undo, planners run in the background, predicted curves, export for
QGroundControl, Mission Planner and Google Earth) and the command line pdm
(validate, simulate, plan, benchmark, export and import missions), with the
scenarios of the paper it implements.")
set(CPACK_DEBIAN_UNSPECIFIED_PACKAGE_SECTION science)
# Qt loads the SVG icon engine and image plugins (libqt6svg6) at run time, where shlibdeps cannot see them:
# without them the toolbar and window icons are blank but everything works, so Recommends, not Depends.
set(CPACK_DEBIAN_UNSPECIFIED_PACKAGE_RECOMMENDS libqt6svg6)
set(CPACK_DEBIAN_UNSPECIFIED_PACKAGE_SUGGESTS "python3-pdm, libpdmcore-dev")

set(CPACK_DEBIAN_LIB_PACKAGE_NAME ${PDM_LIB_PACKAGE})
set(CPACK_DEBIAN_LIB_PACKAGE_SECTION libs)
set(CPACK_DEBIAN_LIB_DESCRIPTION "prognostic decision making for UAV replanning (shared library)
${pdm_about}

This package holds the shared library libpdmcore: scenarios, the flight
simulator, the planners, prediction under uncertainty and the mission loop
behind a C++ API.")
# The shlibs file names this package for the SONAME, so that programs linked against it depend on it.
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)  # global in CPack; only the library has a SONAME
# The ldconfig cache is refreshed by libc's trigger (Debian policy 8.1.1). CPack 3.25 also writes postinst and
# postrm scripts that call ldconfig themselves; tools/package.sh drops them from this package.
set(CPACK_DEBIAN_LIB_PACKAGE_CONTROL_EXTRA ${CMAKE_CURRENT_SOURCE_DIR}/triggers)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS_POLICY ">=")

set(CPACK_DEBIAN_DEV_PACKAGE_NAME libpdmcore-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "${PDM_LIB_PACKAGE} (= ${PROJECT_VERSION})")
set(CPACK_DEBIAN_DEV_DESCRIPTION "prognostic decision making for UAV replanning (development files)
${pdm_about}

This package holds what a C++ program needs to use the library: the headers
<pdm/pdm.h> and the CMake package PdmCore (find_package(PdmCore CONFIG),
target PdmCore::core).")

set(CPACK_DEBIAN_PYTHON_PACKAGE_NAME python3-pdm)
set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION python)
# dpkg-shlibdeps sees the C and C++ runtimes; the library of this same build it finds in the build tree (below)
# but knows no package of (it is not installed yet), and it cannot see the Python ABI the module was built for,
# nor numpy, which the module imports at run time: those are written here.
find_package(Python3 COMPONENTS Interpreter)
math(EXPR pdm_python_next "${Python3_VERSION_MINOR} + 1")
set(CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS
    "${PDM_LIB_PACKAGE} (= ${PROJECT_VERSION}), python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}~), python3 (<< ${Python3_VERSION_MAJOR}.${pdm_python_next}), python3-numpy")
set(CPACK_DEBIAN_PYTHON_DESCRIPTION "prognostic decision making for UAV replanning (Python 3 module)
${pdm_about}

This package holds the Python 3 module pdm: load a scenario, simulate, plan,
predict under uncertainty and rehearse flights from scripts, with trajectories
and curves as numpy arrays.")

set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# Depends: computed by dpkg-shlibdeps from the installed ELF files; only what it cannot see is written above.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS ${PROJECT_BINARY_DIR}/lib)  # where libpdmcore is built
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)   # PACKAGE_VERSION_ARCH.deb
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_STRIP_FILES ON)
set(CPACK_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS
    OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
set(CPACK_PACKAGING_INSTALL_PREFIX ${CMAKE_INSTALL_PREFIX})
include(CPack)
