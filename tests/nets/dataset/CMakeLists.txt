if(TARGET sp::dataset)
  sp_add_test(dataset_tests SOURCES dataset_test.cpp augment_test.cpp augment_flip_test.cpp bounds_test.cpp LIBS sp::dataset)
endif()
