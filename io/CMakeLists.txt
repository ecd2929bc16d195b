# perigee::io: the edges shared by the CLI and the GUI (Qt Core only): unit-aware JSON, CSV
# and table reports of core results, and session files. Keeps the CLI output and the GUI's
# exports byte-identical by construction.
add_library(perigee_io
  src/report.cpp
  src/report_keys.cpp
  src/design_report.cpp
  src/session.cpp
  src/departure_report.cpp
  src/families_report.cpp
  src/reason_text.cpp
)
add_library(perigee::io ALIAS perigee_io)
target_include_directories(perigee_io PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(perigee_io
  PUBLIC perigee::core Qt6::Core
  PRIVATE perigee::warnings perigee::sanitizers)
set_target_properties(perigee_io PROPERTIES OUTPUT_NAME perigee-io)
