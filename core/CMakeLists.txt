# perigee::core: the physics and the solvers. No Qt.
# NLopt (Debian libnlopt-cxx-dev for nlopt.hpp, which pulls in libnlopt-dev and its CMake
# package NLopt::nlopt): SLSQP for the finite-burn design (design.cpp), private.
find_package(NLopt CONFIG REQUIRED)
add_library(perigee_core
  src/error.cpp
  src/units.cpp
  src/reason.cpp
  src/problem.cpp
  src/target.cpp
  src/model.cpp
  src/approximate.cpp
  src/solver.cpp
  src/tradeoff.cpp
  src/optimum.cpp
  src/kepler.cpp
  src/propagation.cpp
  src/copps.cpp
  src/design.cpp
  src/gravity.cpp
  src/departure.cpp
  src/opening.cpp
  src/families.cpp
)
add_library(perigee::core ALIAS perigee_core)
# Not installed: only the two executables are (perigee and perigee-cli link it statically).
target_include_directories(perigee_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(perigee_core
  PUBLIC Eigen3::Eigen
  PRIVATE Boost::headers NLopt::nlopt perigee::warnings perigee::sanitizers)
target_compile_features(perigee_core PUBLIC cxx_std_20)
set_target_properties(perigee_core PROPERTIES POSITION_INDEPENDENT_CODE ON OUTPUT_NAME perigee-core)
