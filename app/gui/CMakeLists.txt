# perigee: the workbench executable. Thin: everything is in perigee::widgets.
add_executable(perigee main.cpp)
target_link_libraries(perigee PRIVATE perigee::widgets perigee::resources perigee::warnings perigee::sanitizers)
target_compile_definitions(perigee PRIVATE PERIGEE_VERSION="${PROJECT_VERSION}")
install(TARGETS perigee RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
