# sp::dataset: the dataset format (reader, writer), the bounded file reading every loader of a
# user's file shares (bounded_read, json_doc) and the paper's augmentations. No torch, so the
# recorder, the fuzz targets and tests build without it; the trainer links it.
add_library(speedpilot_dataset
  types.cpp bounded_read.cpp json_doc.cpp labels_csv.cpp metadata_json.cpp dataset_writer.cpp dataset.cpp
  sequence.cpp augment_config.cpp augment_zoom_stop.cpp augment_zero_cap.cpp augment_crop.cpp augment_flip.cpp
  augment_filter.cpp)
target_link_libraries(speedpilot_dataset
  PUBLIC sp::common ${OpenCV_LIBS} nlohmann_json::nlohmann_json
  PRIVATE speedpilot_warnings)
add_library(sp::dataset ALIAS speedpilot_dataset)
