# QBENCHMARK targets (not tests): build, then run e.g. ./build/bench/core/perigee-bench-core.
# `cmake --build build --target bench` runs them all and prints the medians.
function(perigee_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} Qt6::Test perigee::warnings)
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  set_property(GLOBAL APPEND PROPERTY PERIGEE_BENCHES ${name})
endfunction()

foreach(area core truth gui)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

get_property(benches GLOBAL PROPERTY PERIGEE_BENCHES)
set(commands)
foreach(b ${benches})
  list(APPEND commands COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen $<TARGET_FILE:${b}> -median 9)
endforeach()
if(benches)
  add_custom_target(bench ${commands} DEPENDS ${benches} USES_TERMINAL COMMENT "Running benchmarks")
endif()
