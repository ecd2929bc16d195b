# GUI tests: the real widgets driven with QTest, offscreen (perigee_add_test sets the platform).
perigee_add_test(test_session_file SOURCES test_session_file.cpp LIBS perigee::io)
perigee_add_test(test_schedule_table_model SOURCES test_schedule_table_model.cpp LIBS perigee::io perigee::test_support)
perigee_add_test(test_workbench_window SOURCES test_workbench_window.cpp LIBS perigee::widgets)
perigee_add_test(test_workbench_files SOURCES test_workbench_files.cpp LIBS perigee::widgets perigee::cli)
perigee_add_test(test_workbench_command_line SOURCES test_workbench_command_line.cpp LIBS perigee::widgets perigee::io)
perigee_add_test(test_results_presenter SOURCES test_results_presenter.cpp LIBS perigee::widgets)
perigee_add_test(test_figure_export_dialog SOURCES test_figure_export_dialog.cpp LIBS perigee::widgets)
perigee_add_test(test_workbench_messages SOURCES test_workbench_messages.cpp LIBS perigee::widgets)
