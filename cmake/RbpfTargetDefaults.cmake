# One place for the compiler settings every project target shares.
function(rbpf_target_defaults target)
  target_compile_features(${target} PUBLIC cxx_std_17)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wnon-virtual-dtor)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(${target} PRIVATE -Wshadow=local -Wno-psabi)
    endif()
    if(RBPF_WERROR)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
  endif()
endfunction()

# A runtime-loaded filter plugin: a MODULE holding only the entry point.
# The file name follows the pattern the loader accepts: rbpf-plugin-<name>.so
# NO_INSTALL: a test-only plugin, never installed.
function(rbpf_add_plugin target plugin_name)
  cmake_parse_arguments(PLUGIN "NO_INSTALL" "" "" ${ARGN})
  add_library(${target} MODULE ${PLUGIN_UNPARSED_ARGUMENTS})
  rbpf_target_defaults(${target})
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    OUTPUT_NAME "rbpf-plugin-${plugin_name}"
    LIBRARY_OUTPUT_DIRECTORY "${RBPF_PLUGIN_OUTPUT_DIR}"
    CXX_VISIBILITY_PRESET hidden
    INSTALL_RPATH "$ORIGIN/../..")
  target_link_libraries(${target} PRIVATE rbpf::core)
  if(NOT PLUGIN_NO_INSTALL)
    install(TARGETS ${target} LIBRARY DESTINATION "${RBPF_PLUGIN_SUBDIR}")
    set_property(GLOBAL APPEND PROPERTY RBPF_PRODUCT_PLUGINS ${target})
  endif()
endfunction()

# A GoogleTest executable discovered by CTest.
function(rbpf_add_test target)
  add_executable(${target} ${ARGN})
  rbpf_target_defaults(${target})
  target_link_libraries(${target} PRIVATE rbpf::core rbpf_mrpt rbpf_sim rbpf_bench rbpf_live
                                          rbpf_devsim rbpf_live_session mrpt::maps mrpt::obs
                                          GTest::gtest_main)
  target_include_directories(${target} PRIVATE "${CMAKE_SOURCE_DIR}/tests/support")
  target_compile_definitions(${target} PRIVATE
    RBPF_DATASETS_DIR="${RBPF_DATASETS_DIR}"
    RBPF_HAVE_LARGE_LOGS=${RBPF_HAVE_LARGE_LOGS}
    RBPF_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data"
    RBPF_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
    RBPF_PLUGIN_DIR="${RBPF_PLUGIN_OUTPUT_DIR}")
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "RBPF_PLUGIN_PATH=")
endfunction()
