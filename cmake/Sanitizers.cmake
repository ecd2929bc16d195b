# ASan + UBSan for the whole build (PERIGEE_SANITIZE=ON). LeakSanitizer is part of ASan on Linux.
add_library(perigee_sanitizers INTERFACE)
add_library(perigee::sanitizers ALIAS perigee_sanitizers)
if(PERIGEE_SANITIZE)
  target_compile_options(perigee_sanitizers INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(perigee_sanitizers INTERFACE -fsanitize=address,undefined)
endif()
