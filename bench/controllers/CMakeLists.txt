# bench/controllers: fuzzy-adapted vs fixed-gain speed PID on speed steps (table + plot).
#   ./build/bin/controller_steps   (from the repository root)
add_executable(controller_steps controller_steps.cpp)
target_link_libraries(controller_steps PRIVATE sp::controllers sp::vehicle_model sp::plot
                      CLI11::CLI11 speedpilot_warnings)
