# Helpers shared by the tests and the benchmarks (headers only): the thesis's Figure 4.8
# schedule, the Appendix B case's N-burn families. Benchmarks link this target instead of
# reaching into a test directory.
add_library(perigee_test_support INTERFACE)
add_library(perigee::test_support ALIAS perigee_test_support)
target_include_directories(perigee_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(perigee_test_support INTERFACE perigee::core)
