target_sources(rbpf_core PRIVATE
  CarmenLogWriter.cpp
  GroundTruthRelations.cpp
  Lidar.cpp
  Odometry.cpp
  RobotPath.cpp
  SimConfig.cpp
  Simulator.cpp
  World.cpp
  WorldGenerator.cpp
)
