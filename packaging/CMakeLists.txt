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
