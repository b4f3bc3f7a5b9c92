# io: sources (rawlog, CARMEN), odometry interpolation, scan normalisation, the rawlog writer,
# log summaries, and the `rbpf convert` / `rbpf info` commands end to end.
rbpf_add_test(io_tests
  BadInput_test.cpp
  CarmenSource_test.cpp
  Convert_test.cpp
  OdometryInterpolator_test.cpp
  RawlogSource_test.cpp
  ScanNormalization_test.cpp)
target_link_libraries(io_tests PRIVATE mrpt::io ZLIB::ZLIB)
add_dependencies(io_tests rbpf)
