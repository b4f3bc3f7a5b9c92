# `rbpf` (main.cpp) only dispatches: each command runs in the tool that links what it needs.
# The tools live in <prefix>/libexec, beside bin/, in the build tree as in the install tree.
add_executable(rbpf main.cpp)
rbpf_target_defaults(rbpf)
# Only the generated version header: the front door links nothing of the project.
target_include_directories(rbpf PRIVATE "${CMAKE_BINARY_DIR}/generated/include")
install(TARGETS rbpf RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_library(rbpf_cli_common STATIC Args.cpp ProgressLine.cpp StopSignals.cpp ToolMain.cpp)
rbpf_target_defaults(rbpf_cli_common)
target_link_libraries(rbpf_cli_common PUBLIC rbpf::core)

set(rbpf_tool_dir "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBEXECDIR}")
# rbpf-tools links rbpf-core alone, so `rbpf map` on a CARMEN log loads none of MRPT's observation
# and map libraries (a rawlog opens rbpf-mrpt when it is read); rbpf-lab holds the commands that
# make and measure logs, rbpf-live the live stack.
add_executable(rbpf-tools
  ToolsMain.cpp
  MapCommand.cpp
  EvalCommand.cpp
  InfoCommand.cpp
  FiltersCommand.cpp)
add_executable(rbpf-lab LabMain.cpp ConvertCommand.cpp SimCommand.cpp BenchCommand.cpp)
add_executable(rbpf-live LiveMain.cpp LiveCommand.cpp)
target_link_libraries(rbpf-tools PRIVATE rbpf_cli_common nlohmann_json::nlohmann_json)
add_dependencies(rbpf-tools rbpf_mrpt)  # opened at run time
target_link_libraries(rbpf-lab PRIVATE rbpf_cli_common rbpf_mrpt rbpf_sim rbpf_bench
                                       nlohmann_json::nlohmann_json)
target_link_libraries(rbpf-live PRIVATE rbpf_cli_common rbpf_live_session)
foreach(tool rbpf-tools rbpf-lab rbpf-live)
  rbpf_target_defaults(${tool})
  set_target_properties(${tool} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${rbpf_tool_dir}")
  install(TARGETS ${tool} RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR})
endforeach()
add_dependencies(rbpf rbpf-tools rbpf-lab rbpf-live)
