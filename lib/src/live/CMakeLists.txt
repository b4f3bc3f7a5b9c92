# rbpf_live: the drivers of real hardware (Kobuki base, lidars through MRPT's hwdrivers) and the
# live Source over them.
find_package(mrpt-hwdrivers REQUIRED)
rbpf_add_library(rbpf_live
  SOURCES
    KobukiProtocol.cpp
    KobukiPacketParser.cpp
    KobukiKinematics.cpp
    EncoderOdometry.cpp
    SerialPort.cpp
    KobukiDriverParams.cpp
    KobukiDriver.cpp
    DeviceClock.cpp
    LidarDevice.cpp
    LiveSource.cpp
  LINK rbpf_mrpt mrpt::hwdrivers)

# rbpf_devsim: the device simulators (Kobuki on a pseudo-terminal, SCIP 2.0, SICK CoLa-A and
# LMS2xx) and the simulated robot that drives them in a simulated world.
rbpf_add_library(rbpf_devsim
  SOURCES
    SimulatedBase.cpp
    SimulatedKobuki.cpp
    ScipProtocol.cpp
    ScipSimulator.cpp
    LoopbackListener.cpp
    PseudoTerminal.cpp
    ColaProtocol.cpp
    SickLmsSimulator.cpp
    Lms2xxProtocol.cpp
    SickSerialSimulator.cpp
    WaypointPilot.cpp
    SimulatedRobot.cpp
  LINK rbpf_live rbpf_sim)

# rbpf_live_session: a live session (real or simulated devices) from its configuration to the
# output folder; `rbpf live` and the application's Live menu.
rbpf_add_library(rbpf_live_session
  SOURCES
    LiveConfig.cpp
    LiveSession.cpp
    LiveRun.cpp
  LINK rbpf_live rbpf_devsim nlohmann_json::nlohmann_json)
