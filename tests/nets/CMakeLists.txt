# tests/nets: SpeedNet / LateralNet, loss, model files, VisualBackProp, metrics, training step.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dataset/CMakeLists.txt)
  add_subdirectory(dataset)
endif()
# The model card without torch (also what the fuzz build links).
sp_add_test(model_card_tests SOURCES model_card_test.cpp LIBS sp::model_card)
if(TARGET sp::nets)
  # One executable (one precompiled torch header) with one test file per unit.
  sp_add_test(nets_test
    SOURCES net_spec_test.cpp speed_net_test.cpp lateral_net_test.cpp loss_test.cpp metrics_test.cpp
            preprocess_test.cpp visual_backprop_test.cpp model_io_test.cpp train_step_test.cpp
            trainer_test.cpp training_set_test.cpp model_pair_test.cpp train_interrupt_test.cpp
            evaluator_test.cpp
    LIBS sp::nets)
  target_precompile_headers(nets_test PRIVATE <torch/torch.h> <gtest/gtest.h>)

  # Data parallel (c10d Gloo) with real processes: dist_worker is one rank, the test starts them.
  add_executable(dist_worker dist_worker.cpp)
  target_link_libraries(dist_worker PRIVATE sp::nets speedpilot_warnings)
  target_include_directories(dist_worker PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  sp_add_test(nets_data_parallel_test SOURCES data_parallel_test.cpp LIBS sp::nets sp::dataset)
  target_precompile_headers(nets_data_parallel_test REUSE_FROM nets_test)
  target_compile_definitions(nets_data_parallel_test PRIVATE DIST_WORKER="$<TARGET_FILE:dist_worker>")
  add_dependencies(nets_data_parallel_test dist_worker)

  # PyTorch parity of the shipped models (scripts/torch_export): the C++ side writes frames and
  # outputs, the Python side rebuilds each model in PyTorch and compares (1e-4). Skipped (77)
  # where python3-torch is absent. Debian's torch lives in /usr/bin/python3's dist-packages.
  add_executable(torch_parity_dump torch_parity_dump.cpp)
  target_link_libraries(torch_parity_dump PRIVATE sp::nets sp::track_sim speedpilot_warnings)
  find_program(SPEEDPILOT_TORCH_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  find_program(SPEEDPILOT_TORCH_PYTHON NAMES python3)
  if(SPEEDPILOT_TORCH_PYTHON)
    set(_models)
    foreach(m speednet speednet_lstm speednet_vanilla lateralnet)
      list(APPEND _models assets/models/${m})
    endforeach()
    add_test(NAME torch_parity
             COMMAND ${SPEEDPILOT_TORCH_PYTHON} scripts/torch_export/check_parity.py
                     --dump $<TARGET_FILE:torch_parity_dump> ${_models}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(torch_parity PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  endif()
endif()
