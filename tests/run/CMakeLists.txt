rbpf_add_test(run_runner_test Runner_test.cpp)
