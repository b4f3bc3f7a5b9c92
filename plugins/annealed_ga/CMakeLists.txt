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
target_link_libraries(rbpf_annealed_ga PUBLIC rbpf::core PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(rbpf_annealed_ga PROPERTIES CXX_VISIBILITY_PRESET hidden)

# matcher=icp's MRPT part (src/IcpAlign.h), a library the matcher loads on its first use, so that
# mrpt-slam and what it pulls in are not loaded by runs that do not use it.
add_library(rbpf_annealed_ga_icp SHARED src/IcpAlign.cpp)
rbpf_target_defaults(rbpf_annealed_ga_icp)
set_target_properties(rbpf_annealed_ga_icp PROPERTIES
  OUTPUT_NAME rbpf-annealed-ga-icp VERSION ${PROJECT_VERSION} CXX_VISIBILITY_PRESET hidden)
target_link_libraries(rbpf_annealed_ga_icp PRIVATE rbpf::core mrpt::slam)
install(TARGETS rbpf_annealed_ga_icp LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
add_dependencies(rbpf_annealed_ga rbpf_annealed_ga_icp)
target_compile_definitions(rbpf_annealed_ga PRIVATE
  RBPF_ICP_LIBRARY="$<TARGET_SONAME_FILE_NAME:rbpf_annealed_ga_icp>")

rbpf_add_plugin(rbpf_plugin_annealed_ga annealed-ga src/Plugin.cpp)
target_link_libraries(rbpf_plugin_annealed_ga PRIVATE rbpf_annealed_ga)
