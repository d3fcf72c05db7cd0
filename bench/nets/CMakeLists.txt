# bench/nets: batch-1 inference latency of SpeedNet + LateralNet and training throughput.
#   ./build/bin/nets_bench [--threads 2] [--iters 300] [--steps 6]
# compare.sh runs it beside the identical PyTorch model (speednet_torch.py); scaling.sh times
# `train --dist` (1 vs 2 ranks vs 2 threads) and allreduce_bench the gradient all-reduce alone.
if(TARGET sp::nets)
  add_executable(nets_bench nets_bench.cpp)
  target_link_libraries(nets_bench PRIVATE sp::nets CLI11::CLI11 speedpilot_warnings)
  # The gradient all-reduce of `train --dist` alone (scaling.sh starts its ranks).
  add_executable(allreduce_bench allreduce_bench.cpp)
  target_link_libraries(allreduce_bench PRIVATE sp::nets CLI11::CLI11 speedpilot_warnings)
endif()
