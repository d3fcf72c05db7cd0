# plot: PNG figures (line plots, multi-panel) on OpenCV, for docs and run reports.
add_library(speedpilot_plot axis_ticks.cpp figure.cpp)
target_link_libraries(speedpilot_plot PUBLIC sp::common ${OpenCV_LIBS} PRIVATE speedpilot_warnings)
target_include_directories(speedpilot_plot SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
add_library(sp::plot ALIAS speedpilot_plot)
