rbpf_add_test(sim_test
  Lidar_test.cpp
  Odometry_test.cpp
  World_test.cpp
  Relations_test.cpp)
target_link_libraries(sim_test PRIVATE mrpt::io)  # writes a .gridmap to read back

rbpf_add_test(sim_cli_test SimCli_test.cpp)
add_dependencies(sim_cli_test rbpf)
