target_sources(rbpf_core PRIVATE
  TrajectoryIO.cpp
  TimeIndex.cpp
  Ate.cpp
  RelativeError.cpp
  EvalReport.cpp
  MotionNoise.cpp
)
