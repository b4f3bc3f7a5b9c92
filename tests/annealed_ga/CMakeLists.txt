# Tests of the annealed-ga plugin: the algorithm (linked statically) and the plugin end to end.
rbpf_add_test(annealed_ga_tests
  AnnealedProposal_test.cpp
  GaOperators_test.cpp
  GaResampler_test.cpp
  MoveSweep_test.cpp
  AnnealedGaEngine_test.cpp
  ParticleCount_test.cpp
  TwoHypotheses_test.cpp
  DegenerateInput_test.cpp
  MomentFit_test.cpp)
target_link_libraries(annealed_ga_tests PRIVATE rbpf_annealed_ga)

rbpf_add_test(annealed_ga_plugin_tests PluginEndToEnd_test.cpp)
add_dependencies(annealed_ga_plugin_tests rbpf rbpf_plugin_annealed_ga)
