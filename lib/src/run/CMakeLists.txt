target_sources(rbpf_core PRIVATE
  MapConfig.cpp
  MapOutputs.cpp
  PlaybackClock.cpp
  Report.cpp
  ResourceUsage.cpp
  Runner.cpp
  Session.cpp
  SessionFile.cpp
  StepCache.cpp
)
