# Track YAML (track_sim): the loader, the shape checks, the geometry it builds, the writer and the
# reversal. Only those sources are compiled in (no Box2D, OpenCV or renderer): what the fuzzer
# reaches, and a short sanitizer build. Keep the list in step with track.cpp's includes.
set(_ts ${PROJECT_SOURCE_DIR}/track_sim)
sp_add_fuzzer(fuzz_track_yaml
  SOURCES fuzz_track_yaml.cpp ${_ts}/path.cpp ${_ts}/track.cpp ${_ts}/track_loader.cpp
          ${_ts}/track_shape.cpp ${_ts}/track_writer.cpp ${_ts}/track_reverse.cpp
  LIBS sp::common Eigen3::Eigen yaml-cpp)
