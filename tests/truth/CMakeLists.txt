# Truth tests: the integrated finite-burn trajectory and the Copps estimator, each checked
# against an analytic solution, a convergence or conservation property, or a derivation
# stated in the test (never the code's own output).
find_package(Boost REQUIRED)
foreach(t
    test_kepler_coast
    test_integrator_order
    test_thrust_centroid
    test_burn_timing
    test_steering_laws
    test_tolerance_halving
    test_copps_estimate
    test_copps_meter
    test_truth_bad_input
    test_flight_blocks)
  perigee_add_test(${t} SOURCES ${t}.cpp LIBS perigee::core perigee::test_support Boost::headers)
endforeach()
