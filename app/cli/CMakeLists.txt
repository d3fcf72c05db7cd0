# The speedpilot executables: sub-commands as wiring over the libraries.
#   speedpilot       the front end: track / can / tree in-process (starts in milliseconds),
#                    the stack's commands handed to speedpilot-core (app/cli/stack_commands.h)
#   speedpilot-core  every command; links the stack, OpenCV's GUI / video and LibTorch
add_library(speedpilot_cli_files STATIC cli_common.cpp cmd_track.cpp cmd_can.cpp cmd_tree.cpp)
target_include_directories(speedpilot_cli_files PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(speedpilot_cli_files PUBLIC CLI11::CLI11 PRIVATE sp::track_sim sp::can sp::bt sp::runtime
                      speedpilot_warnings)

add_executable(speedpilot main.cpp)
target_link_libraries(speedpilot PRIVATE speedpilot_cli_files speedpilot_warnings)
# Only the shared libraries the file tools call are loaded (the static libraries' transitive
# link lines name LibTorch and the rest of OpenCV; --as-needed drops what no symbol uses).
target_link_options(speedpilot PRIVATE -Wl,--as-needed)

add_executable(speedpilot-core main_core.cpp cmd_sim.cpp cmd_track_map.cpp)
target_link_libraries(speedpilot-core PRIVATE speedpilot_cli_files sp::track_sim sp::can CLI11::CLI11 ${OpenCV_LIBS}
                      speedpilot_warnings)
add_dependencies(speedpilot speedpilot-core)  # the front end is useless without it
# record / import / dataset: need sp::dataset (built with nets/, see app/recording).
if(SPEEDPILOT_BUILD_NETS)
  target_sources(speedpilot-core PRIVATE cmd_record.cpp cmd_import.cpp cmd_dataset.cpp)
  target_link_libraries(speedpilot-core PRIVATE sp::recording)
  target_compile_definitions(speedpilot-core PRIVATE SPEEDPILOT_HAS_RECORDING=1)
endif()
# train / eval / explain: the networks (sp::nets; torch stays behind its torch-free headers).
if(SPEEDPILOT_BUILD_NETS)
  target_sources(speedpilot-core PRIVATE cmd_train.cpp cmd_eval.cpp cmd_explain.cpp)
  target_link_libraries(speedpilot-core PRIVATE sp::nets sp::plot)
  target_compile_definitions(speedpilot-core PRIVATE SPEEDPILOT_HAS_NETS=1)
endif()
# demo / endurance / replay / drive: the closed-loop stack, its HUD and run logs.
target_sources(speedpilot-core PRIVATE cmd_demo.cpp cmd_endurance.cpp cmd_replay.cpp cmd_drive.cpp)
target_link_libraries(speedpilot-core PRIVATE sp::endurance sp::drive sp::hud sp::runlog sp::plot)
