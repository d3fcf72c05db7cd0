# app/report: PNG figures (line plots, multi-panel) on OpenCV, for docs and run reports.
add_library(speedpilot_report axis_ticks.cpp figure.cpp)
target_link_libraries(speedpilot_report PUBLIC sp::common ${OpenCV_LIBS} PRIVATE speedpilot_warnings)
target_include_directories(speedpilot_report SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
add_library(sp::report ALIAS speedpilot_report)
