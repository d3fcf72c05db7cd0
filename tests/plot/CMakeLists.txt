# tests/plot: figures are written with the expected size, data drawn where expected.
sp_add_test(report_axis_ticks_test SOURCES axis_ticks_test.cpp LIBS sp::plot)
sp_add_test(report_figure_test SOURCES figure_test.cpp LIBS sp::plot)
