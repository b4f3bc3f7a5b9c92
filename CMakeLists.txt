cmake_minimum_required(VERSION 3.16)
project(rbpf_studio VERSION 0.1.0 LANGUAGES CXX)

option(RBPF_WERROR "Treat compiler warnings as errors" OFF)
option(RBPF_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RBPF_BUILD_GUI "Build the rbpf-studio desktop application (Qt5)" ON)
# The fuzz build (docs/RELIABILITY.md): clang, everything instrumented for libFuzzer with
# AddressSanitizer and UndefinedBehaviorSanitizer; builds the fuzz-* executables, no tests.
option(RBPF_FUZZ "Build the libFuzzer targets (clang only)" OFF)
# The sanitizer build (tests/sanitizers/run.sh): every target with AddressSanitizer (leaks
# included) and UndefinedBehaviorSanitizer, any UB report fatal.
option(RBPF_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  message(STATUS "No build type given; using RelWithDebInfo for this build tree")
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type")
endif()

# Build-tree layout mirrors the install layout, so the plugin search
# (<exe dir>/../lib/rbpf-studio/plugins) works in both.
include(GNUInstallDirs)
set(RBPF_PLUGIN_SUBDIR "${CMAKE_INSTALL_LIBDIR}/rbpf-studio/plugins")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(RBPF_PLUGIN_OUTPUT_DIR "${CMAKE_BINARY_DIR}/${RBPF_PLUGIN_SUBDIR}")
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

include(cmake/RbpfTargetDefaults.cmake)
if(RBPF_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RBPF_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(RBPF_BUILD_TESTS OFF)
  set(RBPF_BUILD_GUI OFF)
  string(APPEND CMAKE_CXX_FLAGS " -fsanitize=fuzzer-no-link,address,undefined"
                                " -fno-sanitize-recover=undefined -fno-omit-frame-pointer")
  string(APPEND CMAKE_SHARED_LINKER_FLAGS " -fsanitize=address,undefined")
  string(APPEND CMAKE_MODULE_LINKER_FLAGS " -fsanitize=address,undefined")
  string(APPEND CMAKE_EXE_LINKER_FLAGS " -fsanitize=address,undefined")
elseif(RBPF_SANITIZE)
  string(APPEND CMAKE_CXX_FLAGS " -fsanitize=address,undefined -fno-sanitize-recover=undefined"
                                " -fno-omit-frame-pointer")
  string(APPEND CMAKE_SHARED_LINKER_FLAGS " -fsanitize=address,undefined")
  string(APPEND CMAKE_MODULE_LINKER_FLAGS " -fsanitize=address,undefined")
  string(APPEND CMAKE_EXE_LINKER_FLAGS " -fsanitize=address,undefined")
endif()

find_package(mrpt-maps REQUIRED)
find_package(mrpt-obs REQUIRED)
find_package(mrpt-slam REQUIRED)
find_package(mrpt-io REQUIRED)
find_package(mrpt-containers REQUIRED)
find_package(mrpt-system REQUIRED)
find_package(mrpt-poses REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(octomap REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FYAML REQUIRED IMPORTED_TARGET libfyaml)  # YAML syntax errors with their line
find_package(nlohmann_json 3.11 REQUIRED)  # report.json, live.json and the --json outputs
if(RBPF_BUILD_GUI)
  find_package(Qt5 REQUIRED COMPONENTS Widgets Charts Test)
endif()

if(RBPF_SANITIZE)
  # Every target created from here on links the bounded operator new (lib/src/core/CMakeLists.txt).
  add_library(rbpf_bounded_allocation OBJECT lib/src/core/BoundedAllocation.cpp)
  target_include_directories(rbpf_bounded_allocation PRIVATE lib/include)
  set_target_properties(rbpf_bounded_allocation PROPERTIES POSITION_INDEPENDENT_CODE ON)
  link_libraries(rbpf_bounded_allocation)
endif()
add_subdirectory(lib)
add_subdirectory(plugins)
add_subdirectory(app)

# `product`: the executables and plugins a user runs, without the tests (packaging/quickstart.sh).
get_property(rbpf_product_plugins GLOBAL PROPERTY RBPF_PRODUCT_PLUGINS)
add_custom_target(product)
add_dependencies(product rbpf ${rbpf_product_plugins})
if(TARGET rbpf-studio)
  add_dependencies(product rbpf-studio)
endif()

if(RBPF_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(benchmark REQUIRED)  # libbenchmark-dev: the kernel benchmarks (tests/benchmarks)
  add_subdirectory(tests)
endif()

if(RBPF_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

add_subdirectory(packaging)
