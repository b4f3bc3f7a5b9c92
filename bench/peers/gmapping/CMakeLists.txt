# OpenSLAM GMapping as a peer for timing (bench/gmapping-side-by-side.py): GMapping's own libraries,
# built from a checkout of its sources (https://github.com/ros-perception/openslam_gmapping, not a
# Debian package) without catkin, and this folder's offline driver, gmapping-peer.cpp.
#   cmake -S bench/peers/gmapping -B /tmp/gmapping-peer -G Ninja -DCMAKE_BUILD_TYPE=Release \
#         -DGMAPPING_SOURCE=/path/to/openslam_gmapping
#   ninja -C /tmp/gmapping-peer
cmake_minimum_required(VERSION 3.16)
project(gmapping_peer CXX)
set(CMAKE_CXX_STANDARD 17)
set(GMAPPING_SOURCE "" CACHE PATH "a checkout of OpenSLAM GMapping's sources")
if(NOT EXISTS "${GMAPPING_SOURCE}/gridfastslam/gridslamprocessor.cpp")
  message(FATAL_ERROR "GMAPPING_SOURCE=${GMAPPING_SOURCE} is not a checkout of openslam_gmapping "
                      "(no gridfastslam/gridslamprocessor.cpp in it)")
endif()
find_package(ZLIB REQUIRED)
set(G "${GMAPPING_SOURCE}")
# GMapping's headers include export headers its catkin build generates; all of them are empty here
# (one static library).
set(EXPORTS "${CMAKE_BINARY_DIR}/export")
foreach(header utils/utils sensor/sensor_base/sensor_base sensor/sensor_odometry/sensor_odometry
               sensor/sensor_range/sensor_range log/log configfile/configfile
               scanmatcher/scanmatcher gridfastslam/gridfastslam)
  get_filename_component(lib "${header}" NAME)
  string(TOUPPER "${lib}" macro)
  file(WRITE "${EXPORTS}/gmapping/${header}_export.h" "#pragma once\n#define ${macro}_EXPORT\n")
endforeach()
add_library(gmapping STATIC
  "${G}/utils/stat.cpp" "${G}/utils/movement.cpp"
  "${G}/sensor/sensor_base/sensor.cpp" "${G}/sensor/sensor_base/sensorreading.cpp"
  "${G}/sensor/sensor_odometry/odometrysensor.cpp" "${G}/sensor/sensor_odometry/odometryreading.cpp"
  "${G}/sensor/sensor_range/rangesensor.cpp" "${G}/sensor/sensor_range/rangereading.cpp"
  "${G}/scanmatcher/smmap.cpp" "${G}/scanmatcher/scanmatcher.cpp" "${G}/scanmatcher/eig3.cpp"
  "${G}/gridfastslam/gridslamprocessor_tree.cpp" "${G}/gridfastslam/motionmodel.cpp"
  "${G}/gridfastslam/gridslamprocessor.cpp")
target_include_directories(gmapping SYSTEM PUBLIC "${G}/include" "${EXPORTS}")
add_executable(gmapping-peer gmapping-peer.cpp)
target_link_libraries(gmapping-peer gmapping ZLIB::ZLIB)
target_compile_options(gmapping-peer PRIVATE -Wall -Wextra)
