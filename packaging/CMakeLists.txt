# The CMake package plugins build against (not in the sanitizer build, whose libraries link
# an object library of their own).
if(NOT RBPF_SANITIZE)
  include(CMakePackageConfigHelpers)
  install(EXPORT rbpfTargets NAMESPACE rbpf:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rbpf)
  configure_package_config_file(rbpfConfig.cmake.in
    "${CMAKE_CURRENT_BINARY_DIR}/rbpfConfig.cmake"
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rbpf)
  write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/rbpfConfigVersion.cmake"
    VERSION ${PROJECT_VERSION} COMPATIBILITY ExactVersion)
  install(FILES "${CMAKE_CURRENT_BINARY_DIR}/rbpfConfig.cmake"
                "${CMAKE_CURRENT_BINARY_DIR}/rbpfConfigVersion.cmake"
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rbpf)
endif()

# The desktop integration and the manual pages (gzipped, as Debian installs them).
install(FILES rbpf-studio.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES rbpf-studio.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
set(rbpf_man_pages)
foreach(page rbpf rbpf-studio)
  configure_file(man/${page}.1 "${CMAKE_CURRENT_BINARY_DIR}/man/${page}.1" @ONLY)
  add_custom_command(OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/man/${page}.1.gz"
    COMMAND gzip -9 -n -f -k "${CMAKE_CURRENT_BINARY_DIR}/man/${page}.1"
    DEPENDS "${CMAKE_CURRENT_BINARY_DIR}/man/${page}.1" VERBATIM)
  list(APPEND rbpf_man_pages "${CMAKE_CURRENT_BINARY_DIR}/man/${page}.1.gz")
endforeach()
add_custom_target(man_pages ALL DEPENDS ${rbpf_man_pages})
install(FILES ${rbpf_man_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

# `cpack -G DEB` in the build folder (README, "Installing"): one package with the programs, the
# plugins, the libraries they need, the desktop entry, the icon and the manual pages. Its
# Debian dependencies come from dpkg-shlibdeps (the libraries the binaries link), so the list
# follows the build.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME rbpf-studio)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "2D laser grid mapping with Rao-Blackwellized particle filters")
set(CPACK_PACKAGE_DESCRIPTION
    "RBPF Studio maps MRPT rawlogs and CARMEN logs, and live Kobuki + lidar sessions, with
particle filters loaded as plugins (annealed-ga, basic, gaussian-resampling, mrpt-rbpf); rbpf is
its command line, rbpf-studio its desktop application.")
set(CPACK_PACKAGE_CONTACT "RBPF Studio developers <rbpf-studio@users.noreply.github.com>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The plugins' folder holds libraries dpkg-shlibdeps must find the project's own ones for.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS "${CMAKE_LIBRARY_OUTPUT_DIRECTORY}")
include(CPack)
