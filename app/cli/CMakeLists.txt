# perigee-cli. The command line lives in the perigee::cli library (cli.cpp) so that the tests
# drive it in-process; the executable is only main().
add_library(perigee_cli STATIC cli.cpp cli.h)
add_library(perigee::cli ALIAS perigee_cli)
target_include_directories(perigee_cli PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(perigee_cli
  PUBLIC perigee::io Qt6::Core
  PRIVATE perigee::warnings perigee::sanitizers)
target_compile_definitions(perigee_cli PRIVATE PERIGEE_VERSION="${PROJECT_VERSION}")

add_executable(perigee-cli main.cpp)
target_link_libraries(perigee-cli PRIVATE perigee::cli perigee::warnings perigee::sanitizers)
install(TARGETS perigee-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
