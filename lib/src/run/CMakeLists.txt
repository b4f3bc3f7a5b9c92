target_sources(rbpf_core PRIVATE
  MapConfig.cpp
  MapOutputs.cpp
  Report.cpp
  ResourceUsage.cpp
  Runner.cpp
)
