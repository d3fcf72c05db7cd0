# The speedpilot executable: sub-commands as wiring over the libraries.
add_executable(speedpilot main.cpp asset_path.cpp cmd_sim.cpp cmd_track.cpp cmd_can.cpp)
target_link_libraries(speedpilot PRIVATE sp::track_sim sp::can CLI11::CLI11 ${OpenCV_LIBS} speedpilot_warnings)
# record / import / dataset: need sp::dataset (built with nets/, see app/recording).
if(SPEEDPILOT_BUILD_NETS)
  target_sources(speedpilot PRIVATE cmd_record.cpp cmd_import.cpp cmd_dataset.cpp)
  target_link_libraries(speedpilot PRIVATE sp::recording)
  target_compile_definitions(speedpilot PRIVATE SPEEDPILOT_HAS_RECORDING=1)
endif()
# train / eval / explain: the networks (sp::nets; torch stays behind its torch-free headers).
if(SPEEDPILOT_BUILD_NETS)
  target_sources(speedpilot PRIVATE cmd_train.cpp cmd_eval.cpp cmd_explain.cpp)
  target_link_libraries(speedpilot PRIVATE sp::nets sp::plot)
  target_compile_definitions(speedpilot PRIVATE SPEEDPILOT_HAS_NETS=1)
endif()
# demo / endurance / replay / tree: the closed-loop stack, its HUD and run logs.
target_sources(speedpilot PRIVATE cmd_demo.cpp cmd_endurance.cpp cmd_replay.cpp cmd_tree.cpp cmd_drive.cpp)
target_link_libraries(speedpilot PRIVATE sp::endurance sp::drive sp::hud sp::runlog sp::plot)
