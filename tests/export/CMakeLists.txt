# tests for export
rbpf_add_test(export_test
  TrajectoryWriter_test.cpp
  ImageFile_test.cpp
  MapImage_test.cpp
  MrptObjectBytes_test.cpp
  MapFigure_test.cpp
  OctomapExport_test.cpp)
target_link_libraries(export_test PRIVATE ${OpenCV_LIBS} octomap ZLIB::ZLIB)
target_include_directories(export_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS} ${OCTOMAP_INCLUDE_DIRS})
