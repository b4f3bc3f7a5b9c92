target_sources(rbpf_core PRIVATE
  MrptMapFiles.cpp
  ParamJson.cpp
  TrajectoryWriter.cpp
  MapImage.cpp
  MapFigure.cpp
  OctomapExport.cpp
)
