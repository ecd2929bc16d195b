# Medians of the exact first-order / true-optimum solves (core/singleton/src/optimum.cpp).
perigee_add_bench(perigee-bench-optimum SOURCES bench_optimum.cpp LIBS perigee::core)
