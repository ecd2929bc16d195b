# perigee::io: the edges shared by the CLI and the GUI (Qt Core only): unit-aware JSON, CSV
# and table reports of core results, the schedule table model, and session files. Keeps the CLI output and the GUI's
# exports byte-identical by construction.
add_library(perigee_io
  src/report.cpp
  src/report_keys.cpp
  src/schedule_report.cpp
  src/limits_report.cpp
  src/tradeoff_report.cpp
  src/best_report.cpp
  src/optimum_report.cpp
  src/verify_report.cpp
  src/tgo_report.cpp
  src/schedule_table_model.cpp
  include/perigee/io/schedule_table_model.h
  src/design_report.cpp
  src/session.cpp
  src/departure_report.cpp
  src/families_report.cpp
  src/reason_text.cpp
  src/j2_model.cpp
  src/oem.cpp
  src/fly_report.cpp
  include/perigee/io/fly_report.h
  include/perigee/io/oem.h
  include/perigee/io/j2_model.h
  src/which_n_report.cpp
  src/which_n_table_model.cpp
  src/which_n_columns.h
  include/perigee/io/which_n_report.h
)
add_library(perigee::io ALIAS perigee_io)
target_include_directories(perigee_io PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(perigee_io
  PUBLIC perigee::core Qt6::Core
  PRIVATE perigee::warnings perigee::sanitizers)
set_target_properties(perigee_io PROPERTIES AUTOMOC ON OUTPUT_NAME perigee-io)
