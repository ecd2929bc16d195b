# One QtTest executable per unit. perigee_add_test(NAME SOURCES ... LIBS ...) registers it
# with CTest, headless (QT_QPA_PLATFORM=offscreen), with PERIGEE_TEST_DATA pointing at
# tests/data (the thesis tables, copied from shared/reference so the project stands alone).
function(perigee_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} Qt6::Test perigee::warnings perigee::sanitizers)
  target_compile_definitions(${name} PRIVATE PERIGEE_TEST_DATA="${CMAKE_CURRENT_FUNCTION_LIST_DIR}/data")
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endfunction()

file(GLOB areas LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT areas)
# Areas that need the widgets library are skipped when the GUI is not built.
set(gui_areas gui plots)
foreach(area ${areas})
  if(NOT PERIGEE_BUILD_GUI AND area IN_LIST gui_areas)
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
