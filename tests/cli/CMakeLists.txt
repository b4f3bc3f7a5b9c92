rbpf_add_test(cli_map_test MapCli_test.cpp)
add_dependencies(cli_map_test rbpf)
rbpf_add_test(cli_bad_input_test BadInputCli_test.cpp)
add_dependencies(cli_bad_input_test rbpf)
