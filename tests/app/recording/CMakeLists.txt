if(TARGET sp::recording)
  sp_add_test(recording_tests SOURCES recorder_test.cpp video_import_test.cpp speed_log_test.cpp record_stop_test.cpp dagger_test.cpp
    LIBS sp::recording sp::runtime_sim)
endif()
