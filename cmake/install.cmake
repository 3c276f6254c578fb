# Installing Redundancy Lab like a desktop application (the GNUInstallDirs layout that Debian
# uses), the core as a library for other CMake projects, and the Debian package (CPack).
#
# Two components: `runtime` (the programs, scenarios, docs, menu entry, icon, metainfo and man
# pages) and `development` (the core's library, headers and package config). `cmake --install`
# installs both; the .deb splits them into redundancy-lab and redundancy-lab-dev.
#
# The core is installed as a static library, libredlab-core.a. Its interface is young (0.x) and
# hands Eigen types across it, whose layout depends on Eigen's version and on vectorisation
# flags, so a shared library would promise a binary compatibility it cannot keep. Static, the
# two programs carry the core inside them and the package ships no private shared library
# (no SONAME to maintain, no ldconfig trigger), and the code is position-independent, so a
# consumer may still link it into a shared library of its own.

set(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME runtime)
set(REDLAB_DATADIR ${CMAKE_INSTALL_DATADIR}/redundancy-lab)
set(REDLAB_DOCDIR ${CMAKE_INSTALL_DATAROOTDIR}/doc/redundancy-lab)
# The AppStream ID, reverse-DNS as AppStream asks; the .desktop file bears the same name.
set(REDLAB_APP_ID io.github.redundancylab.RedundancyLab)
set(REDLAB_CONFIG_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/RedundancyLab)

# The programs, and the scenarios they find through ../share/redundancy-lab/scenarios beside
# their bin/ (core/CMakeLists.txt). The desktop app also has them built in (scenarios.qrc).
install(TARGETS redundancy-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/scenarios/
        DESTINATION ${REDLAB_DATADIR}/scenarios COMPONENT runtime FILES_MATCHING PATTERN "*.json")
# The docs keep the README's relative links (docs/*.md, docs/screenshots/).
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${REDLAB_DOCDIR} COMPONENT runtime)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${REDLAB_DOCDIR}/docs
        COMPONENT runtime)

if(REDLAB_BUILD_GUI)
  install(TARGETS redundancy-lab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/desktop/${REDLAB_APP_ID}.desktop
          DESTINATION ${CMAKE_INSTALL_DATADIR}/applications COMPONENT runtime)
  configure_file(${PROJECT_SOURCE_DIR}/resources/desktop/${REDLAB_APP_ID}.metainfo.xml.in
                 ${PROJECT_BINARY_DIR}/resources/${REDLAB_APP_ID}.metainfo.xml @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/resources/${REDLAB_APP_ID}.metainfo.xml
          DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo COMPONENT runtime)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/redundancy-lab.svg
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps COMPONENT runtime)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/redundancy-lab.png
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/256x256/apps COMPONENT runtime)
endif()

# Man pages made from each program's own --help (cmake/man_page.cmake), so they cannot drift
# from it. Without help2man the build says so and installs none.
option(REDLAB_MAN_PAGES "Build and install man pages with help2man" ON)
find_program(REDLAB_HELP2MAN help2man)
function(redlab_man_page program description)
  set(page ${PROJECT_BINARY_DIR}/man/${program}.1.gz)
  add_custom_command(
    OUTPUT ${page}
    COMMAND ${CMAKE_COMMAND} -DHELP2MAN=${REDLAB_HELP2MAN} -DPROGRAM=$<TARGET_FILE:${program}>
            -DNAME=${program} "-DDESCRIPTION=${description}" -DVERSION=${PROJECT_VERSION}
            -DINCLUDE=${PROJECT_SOURCE_DIR}/resources/man/${program}.h2m -DOUTPUT=${page}
            -P ${PROJECT_SOURCE_DIR}/cmake/man_page.cmake
    DEPENDS ${program} ${PROJECT_SOURCE_DIR}/cmake/man_page.cmake
            ${PROJECT_SOURCE_DIR}/resources/man/${program}.h2m
    COMMENT "Man page ${program}.1 from ${program} --help"
    VERBATIM)
  add_custom_target(${program}-man ALL DEPENDS ${page})
  install(FILES ${page} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT runtime)
endfunction()
if(REDLAB_MAN_PAGES AND NOT REDLAB_HELP2MAN)
  message(WARNING "help2man not found: no man pages (scripts/lab installs it)")
elseif(REDLAB_MAN_PAGES)
  redlab_man_page(redundancy-cli "redundant planar manipulators from the command line")
  if(REDLAB_BUILD_GUI)
    redlab_man_page(redundancy-lab "redundant planar manipulators, live, in a desktop app")
  endif()
endif()

# The core for other projects: find_package(RedundancyLab) gives RedundancyLab::core.
install(TARGETS redlab_core EXPORT RedundancyLabTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/include/redlab
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT development)
# A forwarding header at each path a header had before 0.2.0, so that programs written for 0.1
# keep compiling; the compiler's note names the new path.
include(${CMAKE_CURRENT_LIST_DIR}/moved_headers.cmake)
set(moved ${REDLAB_MOVED_HEADERS})
while(moved)
  list(POP_FRONT moved old_header new_header)
  file(WRITE ${PROJECT_BINARY_DIR}/moved-headers/${old_header}
       "#pragma once\n"
       "// Redundancy Lab 0.2.0 moved this header to ${new_header}; this one forwards to it.\n"
       "#pragma message(\"${old_header} is now ${new_header}\")\n"
       "#include \"${new_header}\"\n")
endwhile()
# checkTrajectory() and stepsInsideSurfaceOfInfluence() read a whole run, so they left the
# environment for motion/run_report.h; a program that found them at the 0.1 path still does.
file(APPEND ${PROJECT_BINARY_DIR}/moved-headers/redlab/collision_check.h
     "#include \"redlab/motion/run_report.h\"\n")
install(DIRECTORY ${PROJECT_BINARY_DIR}/moved-headers/redlab
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT development)
install(EXPORT RedundancyLabTargets NAMESPACE RedundancyLab:: DESTINATION ${REDLAB_CONFIG_DIR}
        COMPONENT development)
include(CMakePackageConfigHelpers)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/RedundancyLabConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/cmake/RedundancyLabConfig.cmake
                              INSTALL_DESTINATION ${REDLAB_CONFIG_DIR})
# 0.x: a new minor version may change the interface, so only the same minor version matches.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/RedundancyLabConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/RedundancyLabConfig.cmake
              ${PROJECT_BINARY_DIR}/cmake/RedundancyLabConfigVersion.cmake
        DESTINATION ${REDLAB_CONFIG_DIR} COMPONENT development)

# The Debian packages (scripts/lab package): redundancy-lab_<version>_amd64.deb with the
# programs, and redundancy-lab-dev with the core. dpkg-shlibdeps computes the runtime package's
# dependencies from the libraries the programs link.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME redundancy-lab)
set(CPACK_PACKAGE_VENDOR "Redundancy Lab")
set(CPACK_PACKAGE_CONTACT "Redundancy Lab maintainers <redundancy-lab@example.org>"
    CACHE STRING "The Maintainer field of the Debian packages")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime development)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${CPACK_PACKAGE_CONTACT}")
set(CPACK_DEBIAN_PACKAGE_SECTION education)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME redundancy-lab)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Each description's first line is its package's summary. CPACK_PACKAGE_DESCRIPTION_SUMMARY
# stays unset: CPack would put it before both.
set(CPACK_DEBIAN_RUNTIME_DESCRIPTION
    "teaching tool for redundant planar manipulators
Redundancy Lab computes what a robotics text's chapter on redundant
manipulators computes: Jacobians, pseudo-inverses, null spaces, damped least
squares, augmented Jacobians, configuration control and trajectories with
joint-limit and obstacle avoidance. The desktop app redundancy-lab shows the
arm move as students drag the target and the obstacles and switch solvers;
redundancy-cli prints every number and matrix. The book's examples are
included.")
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME redundancy-lab-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
# What a consumer of the static core compiles and links against.
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS "libeigen3-dev (>= 3.3), libbox2d-dev (>= 2.4), libmuparser-dev (>= 2.3)")
set(CPACK_DEBIAN_DEVELOPMENT_DESCRIPTION
    "core of Redundancy Lab as a static C++ library
The Qt-free core of Redundancy Lab (arm models, kinematics, velocity solvers,
additional tasks, trajectories, the scenario format) as a static library with
its headers and a CMake package config: find_package(RedundancyLab) gives the
target RedundancyLab::core.")
include(CPack)
