# Pure vehicle model (no Box2D): shared by the Box2D world and by controller tests.
add_library(speedpilot_vehicle_model powertrain.cpp)
target_link_libraries(speedpilot_vehicle_model PUBLIC sp::common PRIVATE speedpilot_warnings)
add_library(sp::vehicle_model ALIAS speedpilot_vehicle_model)

add_library(speedpilot_track_sim
  path.cpp track.cpp track_loader.cpp track_shape.cpp track_writer.cpp track_reverse.cpp
  track_generator.cpp world.cpp scenario.cpp lap_validator.cpp sim_session.cpp
  expert_driver.cpp expert_run.cpp run_summary.cpp map_renderer.cpp
  appearance.cpp camera_model.cpp camera_ground.cpp camera_scene.cpp camera_renderer.cpp)
target_link_libraries(speedpilot_track_sim
  PUBLIC sp::common sp::vehicle_model Eigen3::Eigen box2d::box2d ${OpenCV_LIBS}
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json speedpilot_warnings)
add_library(sp::track_sim ALIAS speedpilot_track_sim)
