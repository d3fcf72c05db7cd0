sp_add_test(track_sim_tests
  SOURCES path_test.cpp powertrain_test.cpp track_geometry_test.cpp track_loader_test.cpp
          lap_validator_test.cpp determinism_test.cpp collision_test.cpp expert_driver_test.cpp
          track_loader_bounds_test.cpp
  LIBS sp::track_sim GTest::gmock)

sp_add_test(track_generator_tests
  SOURCES track_generator_test.cpp sim_start_test.cpp
  LIBS sp::track_sim GTest::gmock rapidcheck rapidcheck_gtest)

sp_add_test(camera_tests SOURCES camera_renderer_test.cpp LIBS sp::track_sim)
