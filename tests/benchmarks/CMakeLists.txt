# The kernel benchmarks (Google Benchmark, Debian's libbenchmark-dev; docs/PERFORMANCE.md). The
# test runs each once, briefly, so CI keeps them building and running; it asserts no figure.
add_executable(kernel_benchmarks Kernels_benchmark.cpp)
rbpf_target_defaults(kernel_benchmarks)
target_include_directories(kernel_benchmarks PRIVATE "${CMAKE_SOURCE_DIR}/tests/annealed_ga")
target_link_libraries(kernel_benchmarks PRIVATE rbpf_annealed_ga benchmark::benchmark)
add_test(NAME KernelBenchmarks.RunOnce
         COMMAND kernel_benchmarks --benchmark_min_time=0.001)
