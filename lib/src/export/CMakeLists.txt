target_sources(rbpf_core PRIVATE
  MrptMapFiles.cpp
  ParamJson.cpp
  TrajectoryWriter.cpp
  MapImage.cpp
  OctomapExport.cpp
)
