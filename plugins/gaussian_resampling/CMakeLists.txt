# gaussian-resampling: the algorithm as a static library (linked by the tests), and the
# MODULE holding only the plugin entry point.
add_library(rbpf_gaussian_resampling STATIC
  GaussianResampler.cpp
  GaussianResamplingFilter.cpp)
rbpf_target_defaults(rbpf_gaussian_resampling)
target_include_directories(rbpf_gaussian_resampling PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rbpf_gaussian_resampling PUBLIC rbpf::core)

rbpf_add_plugin(rbpf_plugin_gaussian_resampling gaussian-resampling Plugin.cpp)
target_link_libraries(rbpf_plugin_gaussian_resampling PRIVATE rbpf_gaussian_resampling)
