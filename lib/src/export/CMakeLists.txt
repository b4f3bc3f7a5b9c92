target_sources(rbpf_core PRIVATE
  MrptMapFiles.cpp
  ParamJson.cpp
  TrajectoryWriter.cpp
  MapImage.cpp
  ImageFile.cpp
  MapFigure.cpp
  OctomapExport.cpp
)
