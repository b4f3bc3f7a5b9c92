target_sources(rbpf_core PRIVATE
  KobukiProtocol.cpp
  KobukiPacketParser.cpp
  KobukiKinematics.cpp
  EncoderOdometry.cpp
  SimulatedBase.cpp
  SerialPort.cpp
  KobukiDriverParams.cpp
  KobukiDriver.cpp
  SimulatedKobuki.cpp
  ScipProtocol.cpp
  ScipSimulator.cpp
  LoopbackListener.cpp
  PseudoTerminal.cpp
  DeviceClock.cpp
  LidarDevice.cpp
  LiveSource.cpp
  WaypointPilot.cpp
  SimulatedRobot.cpp
  LiveConfig.cpp
  LiveSession.cpp
  LiveOutputs.cpp
)
target_sources(rbpf_core PRIVATE ColaProtocol.cpp SickLmsSimulator.cpp)
target_sources(rbpf_core PRIVATE Lms2xxProtocol.cpp SickSerialSimulator.cpp)
