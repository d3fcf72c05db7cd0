# bench/nets: batch-1 inference latency of SpeedNet + LateralNet and training throughput.
#   ./build/bin/nets_bench [--threads 2] [--iters 300] [--steps 6]
# compare.sh runs it beside the identical PyTorch model (speednet_torch.py).
if(TARGET sp::nets)
  add_executable(nets_bench nets_bench.cpp)
  target_link_libraries(nets_bench PRIVATE sp::nets CLI11::CLI11 speedpilot_warnings)
endif()
