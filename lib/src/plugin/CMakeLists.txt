# The project version every plugin bakes into its build signature (rbpf/plugin/Version.h).
set(RBPF_PLUGIN_GENERATED_INCLUDE "${CMAKE_BINARY_DIR}/generated/include")
configure_file(Version.h.in "${RBPF_PLUGIN_GENERATED_INCLUDE}/rbpf/plugin/Version.h" @ONLY)
target_include_directories(rbpf_core PUBLIC
  $<BUILD_INTERFACE:${RBPF_PLUGIN_GENERATED_INCLUDE}>)
install(FILES "${RBPF_PLUGIN_GENERATED_INCLUDE}/rbpf/plugin/Version.h"
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rbpf/plugin)

target_sources(rbpf_core PRIVATE
  PluginLoader.cpp
  FilterRegistry.cpp
  BuiltInFilters.cpp
)
