# rbpf_sim: simulated worlds, robots and their logs (`rbpf sim`, the bench's sim datasets, the
# device simulators' world).
rbpf_add_library(rbpf_sim
  SOURCES
    CarmenLogWriter.cpp
    GroundTruthRelations.cpp
    Lidar.cpp
    Odometry.cpp
    RobotPath.cpp
    SimConfig.cpp
    Simulator.cpp
    World.cpp
    WorldGenerator.cpp
  LINK rbpf_mrpt mrpt::io ${OpenCV_LIBS})
target_include_directories(rbpf_sim SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
