# tests for eval
rbpf_add_test(eval_test
  TrajectoryIO_test.cpp
  TimeIndex_test.cpp
  Ate_test.cpp
  RelativeError_test.cpp
  EvalReport_test.cpp
  RadishEval_test.cpp
  MotionNoise_test.cpp)
target_link_libraries(eval_test PRIVATE ZLIB::ZLIB)

rbpf_add_test(eval_cli_test EvalCli_test.cpp)
add_dependencies(eval_cli_test rbpf)
