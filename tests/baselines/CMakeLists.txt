# The baseline plugins: gaussian-resampling (E31-E32) and the mrpt-rbpf adapter.
rbpf_add_test(baselines_gaussian_test GaussianResampler_test.cpp)
target_link_libraries(baselines_gaussian_test PRIVATE rbpf_gaussian_resampling)

rbpf_add_test(baselines_mrpt_test MrptRbpf_test.cpp)
target_link_libraries(baselines_mrpt_test PRIVATE rbpf_mrpt_rbpf)

rbpf_add_test(baselines_cli_test BaselinesCli_test.cpp)
add_dependencies(baselines_cli_test rbpf rbpf_plugin_gaussian_resampling rbpf_plugin_mrpt_rbpf)
