# Plot widget tests: one QtTest class per widget, headless. Numbers asserted come from the
# thesis tables (tests/data), exact derivations stated in the test, or the core's own answer
# for the same inputs when the test checks that the widget shows what the core says.
foreach(t
    test_plot_style
    test_figure_export
    test_schedule_chart
    test_orbit_view
    test_tradeoff_chart
    test_families_chart
    test_verification_chart
    test_copps_panel
    test_plot_gallery
    test_design_chart
    test_design_time_chart)
    perigee_add_test(${t} SOURCES ${t}.cpp plot_fixtures.h LIBS perigee::widgets perigee::test_support)
endforeach()
# The design offer is checked against perigee-cli design, run in-process.
target_link_libraries(test_design_chart PRIVATE perigee::cli)
