# rbpf_core: the Qt-free library every app and plugin links.
find_package(mrpt-hwdrivers REQUIRED)  # live lidars (src/live)
add_library(rbpf_core SHARED)
add_library(rbpf::core ALIAS rbpf_core)
rbpf_target_defaults(rbpf_core)
set_target_properties(rbpf_core PROPERTIES OUTPUT_NAME rbpf-core VERSION ${PROJECT_VERSION})
target_include_directories(rbpf_core
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(rbpf_core
  PUBLIC mrpt::maps mrpt::obs mrpt::poses mrpt::containers mrpt::system Eigen3::Eigen
  PRIVATE mrpt::io mrpt::slam mrpt::hwdrivers ${OpenCV_LIBS} octomap ZLIB::ZLIB PkgConfig::FYAML
  ${CMAKE_DL_LIBS})
target_include_directories(rbpf_core SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS} ${OCTOMAP_INCLUDE_DIRS})
target_compile_definitions(rbpf_core PRIVATE
  RBPF_VERSION="${PROJECT_VERSION}"
  RBPF_PLUGIN_SUBDIR="${RBPF_PLUGIN_SUBDIR}")
# MRPT's headers dominate compile time: precompile the heavy ones once.
target_precompile_headers(rbpf_core PRIVATE
  <mrpt/maps/COccupancyGridMap2D.h>
  <mrpt/obs/CObservation2DRangeScan.h>
  <vector> <string> <memory>)

add_subdirectory(src/core)
add_subdirectory(src/io)
add_subdirectory(src/map)
add_subdirectory(src/filter)
add_subdirectory(src/plugin)
add_subdirectory(src/eval)
add_subdirectory(src/export)
add_subdirectory(src/run)
add_subdirectory(src/sim)
add_subdirectory(src/live)
add_subdirectory(src/bench)

install(TARGETS rbpf_core EXPORT rbpfTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/rbpf DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
