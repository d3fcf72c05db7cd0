# bench/app: closed-loop stack latency per camera tick, and how fast the loaders refuse hostile inputs.
#   ./build/bin/loop_latency --policy net|oracle   (from the repository root)
if(TARGET sp::nets)
  add_executable(loop_latency loop_latency.cpp)
  target_link_libraries(loop_latency PRIVATE sp::runtime_sim sp::nets CLI11::CLI11 speedpilot_warnings)
endif()
# How fast each loader refuses the hostile inputs of tests/support/hostile_inputs.h.
#   ./build/bin/input_refusal_bench [--repeat 5]   (from the repository root)
if(TARGET sp::recording)
  add_executable(input_refusal_bench input_refusal_bench.cpp)
  target_link_libraries(input_refusal_bench
    PRIVATE sp::track_sim sp::model_card sp::dataset sp::recording nlohmann_json::nlohmann_json speedpilot_warnings)
  target_include_directories(input_refusal_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endif()
