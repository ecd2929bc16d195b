perigee_add_bench(perigee-bench-core SOURCES bench_core.cpp LIBS perigee::core)
