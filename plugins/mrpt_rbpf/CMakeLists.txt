# mrpt-rbpf: the adapter over mrpt::slam::CMetricMapBuilderRBPF as a static library (linked
# by the tests), and the MODULE holding only the plugin entry point.
add_library(rbpf_mrpt_rbpf STATIC
  MrptRbpfConfig.cpp
  MrptRbpfEngine.cpp)
rbpf_target_defaults(rbpf_mrpt_rbpf)
target_include_directories(rbpf_mrpt_rbpf PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rbpf_mrpt_rbpf PUBLIC rbpf::core rbpf_mrpt mrpt::slam mrpt::obs mrpt::maps)

rbpf_add_plugin(rbpf_plugin_mrpt_rbpf mrpt-rbpf Plugin.cpp)
target_link_libraries(rbpf_plugin_mrpt_rbpf PRIVATE rbpf_mrpt_rbpf)
