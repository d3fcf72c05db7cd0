# Simulator + camera renderer benchmark, and the camera pictures of docs/camera.md.
add_executable(track_sim_bench track_sim_bench.cpp)
target_link_libraries(track_sim_bench PRIVATE sp::track_sim speedpilot_warnings)
add_executable(camera_pictures camera_pictures.cpp)
target_link_libraries(camera_pictures PRIVATE sp::track_sim ${OpenCV_LIBS} speedpilot_warnings)
if(TARGET sp::dataset)
  add_executable(augment_pictures augment_pictures.cpp)
  target_link_libraries(augment_pictures PRIVATE sp::dataset ${OpenCV_LIBS} speedpilot_warnings)
endif()
