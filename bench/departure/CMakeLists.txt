# Medians of one aimed departure: both branches, with and without J2.
perigee_add_bench(perigee-bench-departure SOURCES bench_departure.cpp LIBS perigee::core)
