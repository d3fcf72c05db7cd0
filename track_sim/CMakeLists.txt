# Pure vehicle model (no Box2D): shared by the Box2D world and by controller tests.
add_library(speedpilot_vehicle_model powertrain.cpp)
target_link_libraries(speedpilot_vehicle_model PUBLIC sp::common PRIVATE speedpilot_warnings)
add_library(sp::vehicle_model ALIAS speedpilot_vehicle_model)
