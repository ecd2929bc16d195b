add_subdirectory(cli)
if(PERIGEE_BUILD_GUI)
  add_subdirectory(gui)
endif()
