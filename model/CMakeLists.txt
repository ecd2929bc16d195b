# perigee::model: the workbench's application layer, between io and the widgets: the settings
# rules, the results the views show and the background jobs that compute them. Qt Core and
# Concurrent only; nothing here draws.
add_library(perigee_model
  include/perigee/model/backgroundjob.h
  include/perigee/model/burnsinfo.h src/burnsinfo.cpp
  include/perigee/model/coppsjob.h src/coppsjob.cpp
  include/perigee/model/departurejob.h src/departurejob.cpp
  include/perigee/model/designsweep.h src/designsweep.cpp
  include/perigee/model/designtradeoff.h src/designtradeoff.cpp
  include/perigee/model/designwithin.h src/designwithin.cpp
  include/perigee/model/orbitgeometry.h src/orbitgeometry.cpp
  include/perigee/model/reasontext.h src/reasontext.cpp
  include/perigee/model/settingsrules.h src/settingsrules.cpp
  include/perigee/model/targetspan.h src/targetspan.cpp
  include/perigee/model/targettext.h src/targettext.cpp
  include/perigee/model/trajectoryexport.h src/trajectoryexport.cpp
  include/perigee/model/whichn.h src/whichn.cpp
  include/perigee/model/workbenchmodel.h src/workbenchmodel.cpp)
add_library(perigee::model ALIAS perigee_model)
set_target_properties(perigee_model PROPERTIES AUTOMOC ON OUTPUT_NAME perigee-model)
target_include_directories(perigee_model PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# backgroundjob.h is a template over QtConcurrent::run: Concurrent is part of the interface.
target_link_libraries(perigee_model
  PUBLIC perigee::core perigee::io Qt6::Core Qt6::Concurrent
  PRIVATE perigee::warnings perigee::sanitizers)
