# One QtTest executable per unit. perigee_add_test(NAME SOURCES ... LIBS ...) registers it
# with CTest, headless (QT_QPA_PLATFORM=offscreen), with PERIGEE_TEST_DATA pointing at
# tests/data (the thesis tables as printed, kept here so that the project stands alone).
function(perigee_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} Qt6::Test perigee::warnings perigee::sanitizers)
  target_compile_definitions(${name} PRIVATE PERIGEE_TEST_DATA="${CMAKE_CURRENT_FUNCTION_LIST_DIR}/data")
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endfunction()

# Every area listed: a renamed or missing one fails the configure step. The workbench areas
# (its model, widgets and plots) are built with the GUI only.
add_subdirectory(core)
add_subdirectory(optimum)
add_subdirectory(truth)
add_subdirectory(design)
add_subdirectory(departure)
add_subdirectory(cli)
add_subdirectory(hardening)
add_subdirectory(layering)
if(PERIGEE_BUILD_GUI)
  add_subdirectory(model)
  add_subdirectory(gui)
  add_subdirectory(plots)
endif()
