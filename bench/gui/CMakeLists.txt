perigee_add_bench(perigee-bench-gui SOURCES bench_gui.cpp LIBS perigee::widgets)
