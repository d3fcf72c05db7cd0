# tests/nets: SpeedNet / LateralNet, loss, model files, VisualBackProp, metrics, training step.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dataset/CMakeLists.txt)
  add_subdirectory(dataset)
endif()
if(TARGET sp::nets)
  # One executable (one precompiled torch header) with one test file per unit.
  sp_add_test(nets_test
    SOURCES net_spec_test.cpp speed_net_test.cpp lateral_net_test.cpp loss_test.cpp metrics_test.cpp
            preprocess_test.cpp visual_backprop_test.cpp model_io_test.cpp train_step_test.cpp
            trainer_test.cpp
    LIBS sp::nets)
  target_precompile_headers(nets_test PRIVATE <torch/torch.h> <gtest/gtest.h>)
endif()
