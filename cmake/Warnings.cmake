# Project-wide warnings live in one INTERFACE target; every perigee target links it PRIVATE.
add_library(perigee_warnings INTERFACE)
add_library(perigee::warnings ALIAS perigee_warnings)
target_compile_options(perigee_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Wunused -Woverloaded-virtual
    -Wnull-dereference -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough>)
