# nets/: SpeedNet (vanilla / LSTM / LSTM+Lp) and LateralNet in LibTorch, their model files, the
# trainer, the evaluator and VisualBackProp. Torch stays inside this folder: the app talks to the
# torch-free headers (predictor.h, trainer.h, evaluator.h, model_card.h).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dataset/CMakeLists.txt)
  add_subdirectory(dataset)
endif()

# sp::model_card: the network shapes (NetSpec) and the model card, torch-free so that `eval`'s
# loader is fuzzed in the torch-less fuzz build and tools read cards without LibTorch.
add_library(speedpilot_model_card net_spec.cpp model_card.cpp)
target_link_libraries(speedpilot_model_card
  PUBLIC sp::common sp::dataset nlohmann_json::nlohmann_json
  PRIVATE speedpilot_warnings)
add_library(sp::model_card ALIAS speedpilot_model_card)

# The rest needs LibTorch (SPEEDPILOT_BUILD_NETS=OFF: the fuzz and sanitizer builds).
if(NOT SPEEDPILOT_BUILD_NETS)
  return()
endif()

# GLOBAL: the tests and benchmarks link the imported torch targets from other directories.
find_package(Torch REQUIRED GLOBAL)

add_library(speedpilot_nets
  allocator.cpp
  init.cpp
  conv_stack.cpp
  speed_net.cpp
  lateral_net.cpp
  net_factory.cpp
  preprocess.cpp
  loss.cpp
  model_io.cpp
  visual_backprop.cpp
  predictor.cpp
  metrics.cpp
  train_step.cpp
  sequence_predict.cpp
  training_set.cpp
  train_log.cpp
  frame_cache.cpp
  window_sampler.cpp
  train_run.cpp
  phase_frames.cpp
  phase_head.cpp
  phase_e2e.cpp
  data_parallel.cpp
  trainer.cpp
  evaluator.cpp)
# c10d's Gloo process group (data-parallel training) lives in libtorch_cpu; its header needs
# Gloo's (Debian: libgloo-dev, the library libtorch itself links).
find_path(SPEEDPILOT_GLOO_INCLUDE gloo/context.h REQUIRED)
find_library(SPEEDPILOT_GLOO_LIBRARY gloo REQUIRED)
target_link_libraries(speedpilot_nets
  PUBLIC sp::common sp::dataset sp::model_card ${OpenCV_LIBS} nlohmann_json::nlohmann_json ${TORCH_LIBRARIES}
  PRIVATE sp::plot speedpilot_warnings ${SPEEDPILOT_GLOO_LIBRARY})
target_include_directories(speedpilot_nets SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS} ${TORCH_INCLUDE_DIRS})
add_library(sp::nets ALIAS speedpilot_nets)
# torch/torch.h costs ~15 s per translation unit: one precompiled header, reused by the tests.
target_precompile_headers(speedpilot_nets PRIVATE <torch/torch.h>)
