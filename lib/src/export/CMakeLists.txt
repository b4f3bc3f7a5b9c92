target_sources(rbpf_core PRIVATE
  JsonWriter.cpp
  TrajectoryWriter.cpp
  MapImage.cpp
  OctomapExport.cpp
)
