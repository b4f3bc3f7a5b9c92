add_subdirectory(cli)
if(RBPF_BUILD_GUI)
  add_subdirectory(gui)
endif()
