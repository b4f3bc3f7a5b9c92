target_sources(rbpf_core PRIVATE
  ParamJson.cpp
  TrajectoryWriter.cpp
  MapImage.cpp
  OctomapExport.cpp
)
