# sp::recording: `record` (expert or, on policy, the networks + camera -> dataset), `import` (video + speed log -> dataset)
# and dataset statistics. Needs sp::dataset, which nets/ builds (SPEEDPILOT_BUILD_NETS).
if(TARGET speedpilot_dataset)
  add_library(speedpilot_recording recorder.cpp speed_log.cpp video_import.cpp dataset_stats.cpp)
  target_link_libraries(speedpilot_recording
    PUBLIC sp::track_sim sp::dataset ${OpenCV_LIBS}
    PRIVATE sp::runtime_sim speedpilot_warnings)
  add_library(sp::recording ALIAS speedpilot_recording)
endif()
