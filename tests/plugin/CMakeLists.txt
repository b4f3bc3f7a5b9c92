# Plugin loader, filter registry and `rbpf filters` tests, with their own test plugins.

# Test plugins go to a test-only folder, never the product's plugin folder, and are not installed.
set(RBPF_TEST_PLUGIN_DIR "${CMAKE_CURRENT_BINARY_DIR}/plugins")

rbpf_add_plugin(rbpf_test_plugin_recorder recorder RecorderPlugin.cpp NO_INSTALL)
rbpf_add_plugin(rbpf_test_plugin_abi_mismatch abi-mismatch BadPlugin.cpp NO_INSTALL)
target_compile_definitions(rbpf_test_plugin_abi_mismatch PRIVATE RBPF_TEST_BAD_ABI)
rbpf_add_plugin(rbpf_test_plugin_sig_mismatch sig-mismatch BadPlugin.cpp NO_INSTALL)
target_compile_definitions(rbpf_test_plugin_sig_mismatch PRIVATE RBPF_TEST_BAD_SIGNATURE)
rbpf_add_plugin(rbpf_test_plugin_no_entry no-entry BadPlugin.cpp NO_INSTALL)
target_compile_definitions(rbpf_test_plugin_no_entry PRIVATE RBPF_TEST_NO_ENTRY)

set(rbpf_test_plugins rbpf_test_plugin_recorder rbpf_test_plugin_abi_mismatch
                      rbpf_test_plugin_sig_mismatch rbpf_test_plugin_no_entry)
set_target_properties(${rbpf_test_plugins} PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY "${RBPF_TEST_PLUGIN_DIR}")

rbpf_add_test(plugin_tests
  PluginLoader_test.cpp
  FilterRegistry_test.cpp
  FiltersCommand_test.cpp)
target_compile_definitions(plugin_tests PRIVATE
  RBPF_TEST_PLUGIN_DIR="${RBPF_TEST_PLUGIN_DIR}"
  RBPF_TEST_ABI_VERSION_OFFSET=41)
target_link_libraries(plugin_tests PRIVATE ${CMAKE_DL_LIBS})
add_dependencies(plugin_tests rbpf ${rbpf_test_plugins})
