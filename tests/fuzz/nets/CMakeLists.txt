# The dataset files, the model card and the import speed log (nets/dataset, nets/model_card,
# app/recording/speed_log): all torch-free, so they build in the fuzz configuration
# (-DSPEEDPILOT_BUILD_NETS=OFF).
sp_add_fuzzer(fuzz_labels_csv SOURCES fuzz_labels_csv.cpp LIBS sp::dataset)
sp_add_fuzzer(fuzz_dataset_json SOURCES fuzz_dataset_json.cpp LIBS sp::dataset)
sp_add_fuzzer(fuzz_sequence_json SOURCES fuzz_sequence_json.cpp LIBS sp::dataset)
sp_add_fuzzer(fuzz_model_card SOURCES fuzz_model_card.cpp LIBS sp::model_card)
if(TARGET sp::recording)
  sp_add_fuzzer(fuzz_speed_log SOURCES fuzz_speed_log.cpp LIBS sp::recording)
endif()
