# The libraries, by role (docs/ARCHITECTURE.md): rbpf_core (io, map, filter, plugin, eval,
# export, run), which every front end and plugin links, and beside it rbpf_mrpt (MRPT's
# observation and map objects: rawlogs), rbpf_sim (the world simulator), rbpf_bench, rbpf_live
# (the drivers), rbpf_devsim (the device simulators) and rbpf_live_session (live sessions).
# rbpf_core links only MRPT's light libraries (poses, containers, io, system); only rbpf_mrpt
# links mrpt-obs and mrpt-maps, only rbpf_live MRPT's hwdrivers.
add_library(rbpf_core SHARED)
add_library(rbpf::core ALIAS rbpf_core)
rbpf_target_defaults(rbpf_core)
set_target_properties(rbpf_core PROPERTIES OUTPUT_NAME rbpf-core VERSION ${PROJECT_VERSION})
target_include_directories(rbpf_core
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(rbpf_core
  PUBLIC mrpt::poses mrpt::containers mrpt::system Eigen3::Eigen
  PRIVATE mrpt::io opencv_core opencv_imgproc ZLIB::ZLIB PkgConfig::FYAML
          nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
# Calls inside the library go straight to their functions (inlined where worth it), not through
# the PLT as symbol interposition would need: the likelihood's search is called from its loop.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(rbpf_core PRIVATE -fno-semantic-interposition)
endif()
target_include_directories(rbpf_core SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(rbpf_core PRIVATE
  RBPF_VERSION="${PROJECT_VERSION}"
  RBPF_PLUGIN_SUBDIR="${RBPF_PLUGIN_SUBDIR}"
  RBPF_MRPT_LIBRARY="$<TARGET_SONAME_FILE_NAME:rbpf_mrpt>")
# MRPT's headers dominate compile time: precompile the heavy ones once.
target_precompile_headers(rbpf_core PRIVATE
  <mrpt/poses/CPose3D.h>
  <vector> <string> <memory>)

# rbpf_add_library(name SOURCES... [LINK libs...]): one of the libraries beside the core.
function(rbpf_add_library target)
  cmake_parse_arguments(LIB "" "" "SOURCES;LINK" ${ARGN})
  add_library(${target} SHARED ${LIB_SOURCES})
  rbpf_target_defaults(${target})
  string(REPLACE "_" "-" file_name "${target}")
  set_target_properties(${target} PROPERTIES OUTPUT_NAME ${file_name} VERSION ${PROJECT_VERSION})
  target_link_libraries(${target} PUBLIC rbpf_core ${LIB_LINK})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  install(TARGETS ${target} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

add_subdirectory(src/core)
add_subdirectory(src/io)
add_subdirectory(src/map)
add_subdirectory(src/filter)
add_subdirectory(src/plugin)
add_subdirectory(src/eval)
add_subdirectory(src/export)
add_subdirectory(src/run)
add_subdirectory(src/mrpt)
add_subdirectory(src/sim)
add_subdirectory(src/live)
add_subdirectory(src/bench)

install(TARGETS rbpf_core EXPORT rbpfTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
# The core's public headers (what plugins build against); the other libraries' stay in the tree.
install(DIRECTORY include/rbpf DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  PATTERN "live" EXCLUDE PATTERN "sim" EXCLUDE PATTERN "bench" EXCLUDE PATTERN "mrpt" EXCLUDE)
