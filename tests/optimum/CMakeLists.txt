# The exact first-order conditions (3.2-13, Appendix C.5) and the true optimum (core/singleton/src/optimum.cpp).
perigee_add_test(test_optimum_first_order SOURCES test_first_order.cpp shooting.h LIBS perigee::core)
perigee_add_test(test_optimum_true SOURCES test_true_optimum.cpp shooting.h LIBS perigee::core perigee::test_support)
perigee_add_test(test_optimum_input SOURCES test_optimum_input.cpp shooting.h LIBS perigee::core)
