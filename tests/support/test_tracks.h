// Small inline tracks shared by tests (raw YAML, as STYLE.md item 10 asks).
#pragma once

#include <string>

namespace sp::test {

/// A 2 x 60 m oval with 8 m hairpins named `name`: `top` (YAML lines) after the name, then the
/// segments, and `features` (list items, each "  - {...}\n") under `features:`.
inline std::string oval_yaml_named(const std::string& name, const std::string& top, const std::string& features) {
  return "name: " + name + "\n" + top + R"(segments:
  - straight: {length_m: 60.0}
  - arc: {radius_m: 8.0, angle_deg: 180}
  - straight: {length_m: 60.0}
  - arc: {radius_m: 8.0, angle_deg: 180}
features:
)" + (features.empty() ? std::string("  []\n") : features);
}

/// The oval as `test_oval`, a 4 m lane at 40 kph; `features` is appended under `features:`.
inline std::string oval_yaml(const std::string& features = "") {
  return oval_yaml_named("test_oval", "lane_width_m: 4.0\nspeed_limit_kph: 40\n", features);
}

/// Path of the shipped default track, relative to the repository root (tests' cwd).
inline const char* kDefaultTrack = "assets/tracks/test_track.yaml";

}  // namespace sp::test
