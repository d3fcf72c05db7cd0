# speedpilot_drive (sp::drive): the real-car entry point (`speedpilot drive`: the one runtime
# on a CAN vehicle port) and the simulated car as the other end of a bus (`speedpilot car-sim`).
add_library(speedpilot_drive drive_session.cpp car_sim_session.cpp)
target_link_libraries(speedpilot_drive PUBLIC sp::runtime sp::runtime_sim PRIVATE speedpilot_warnings)
add_library(sp::drive ALIAS speedpilot_drive)
