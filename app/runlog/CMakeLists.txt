# speedpilot_runlog: per-tick run logs (JSON lines) and replay through the stack's ControlCore.
add_library(speedpilot_runlog run_log.cpp replay.cpp)
target_link_libraries(speedpilot_runlog PUBLIC sp::runtime PRIVATE nlohmann_json::nlohmann_json speedpilot_warnings)
add_library(sp::runlog ALIAS speedpilot_runlog)
