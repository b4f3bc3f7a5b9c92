add_executable(rbpf
  main.cpp
  Args.cpp
  MapCommand.cpp
  ProgressLine.cpp
  EvalCommand.cpp
  ConvertCommand.cpp
  InfoCommand.cpp
  FiltersCommand.cpp
  SimCommand.cpp
  BenchCommand.cpp
  LiveCommand.cpp)
rbpf_target_defaults(rbpf)
target_link_libraries(rbpf PRIVATE rbpf::core)
install(TARGETS rbpf RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
