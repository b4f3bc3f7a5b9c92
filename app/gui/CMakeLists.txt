# rbpf-studio: the Qt5 Widgets application. The window classes are a static library so the
# GUI tests (tests/gui) drive the very same code.
add_library(rbpf_studio_gui STATIC
  FrameRenderer.cpp
  SessionWorker.cpp
  MapView.cpp
  PlotPanel.cpp
  ParamForm.cpp
  FilterPanel.cpp
  WrappingLabel.cpp
  ScorePanel.cpp
  MainWindow.cpp
  MainWindowLayout.cpp
  MainWindowLive.cpp
  TeleopPad.cpp)
rbpf_target_defaults(rbpf_studio_gui)
set_target_properties(rbpf_studio_gui PROPERTIES AUTOMOC ON)
target_include_directories(rbpf_studio_gui PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(rbpf_studio_gui PUBLIC rbpf::core rbpf_live_session Qt5::Widgets Qt5::Charts)

add_executable(rbpf-studio main.cpp)
rbpf_target_defaults(rbpf-studio)
target_link_libraries(rbpf-studio PRIVATE rbpf_studio_gui)
install(TARGETS rbpf-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
