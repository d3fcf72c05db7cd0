# speedpilot_endurance (sp::endurance): lap-counting endurance runs of the whole stack over
# randomized scenarios (the one runtime on the simulated car), compared with the expert, and
# the comfort figures.
add_library(speedpilot_endurance comfort.cpp endurance.cpp summary_json.cpp)
target_link_libraries(speedpilot_endurance
  PUBLIC sp::runtime_sim
  PRIVATE sp::dataset nlohmann_json::nlohmann_json speedpilot_warnings)
add_library(sp::endurance ALIAS speedpilot_endurance)
