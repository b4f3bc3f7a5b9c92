# annealed-ga: the annealed mixture proposal and adaptive GA resampler (ALGORITHM.md).
# rbpf_annealed_ga holds the algorithm (linked by tests); the MODULE holds only the entry point.
add_library(rbpf_annealed_ga STATIC
  src/AnnealedGaFilter.cpp
  src/AnnealedGaParams.cpp
  src/AnnealedProposal.cpp
  src/GaOperators.cpp
  src/GaResampler.cpp
  src/IcpMatcher.cpp
  src/PoseGaussian.cpp
  src/ScanMatcher.cpp)
rbpf_target_defaults(rbpf_annealed_ga)
target_include_directories(rbpf_annealed_ga PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(rbpf_annealed_ga PUBLIC rbpf::core PRIVATE mrpt::slam)
set_target_properties(rbpf_annealed_ga PROPERTIES CXX_VISIBILITY_PRESET hidden)

rbpf_add_plugin(rbpf_plugin_annealed_ga annealed-ga src/Plugin.cpp)
target_link_libraries(rbpf_plugin_annealed_ga PRIVATE rbpf_annealed_ga)
