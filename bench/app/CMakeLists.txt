# bench/app: closed-loop stack latency per camera tick.
#   ./build/bin/loop_latency --policy net|oracle   (from the repository root)
if(TARGET sp::nets)
  add_executable(loop_latency loop_latency.cpp)
  target_link_libraries(loop_latency PRIVATE sp::runtime_sim sp::nets CLI11::CLI11 speedpilot_warnings)
endif()
