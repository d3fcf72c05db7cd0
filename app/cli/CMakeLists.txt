# The speedpilot executable: sub-commands as wiring over the libraries.
add_executable(speedpilot main.cpp asset_path.cpp cmd_sim.cpp cmd_track.cpp)
target_link_libraries(speedpilot PRIVATE sp::track_sim CLI11::CLI11 ${OpenCV_LIBS} speedpilot_warnings)
