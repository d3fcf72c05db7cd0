// The input files that once cost a loader seconds and gigabytes, or crashed it, before it refused
// them (issues 12 and 15), written once: the unit tests check what each is refused with, and
// bench/app/input_refusal_bench times each refusal.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "support/test_tracks.h"

namespace sp::test {

/// The oval of oval_yaml() as `t`, with `top` (YAML lines) after its name: line 2 is the first of
/// `top`, and the first feature is on line 8 + the lines of `top`.
inline std::string oval_with(const std::string& top, const std::string& features = "") {
  return oval_yaml_named("t", top, features);
}

/// Issue 12's reproducer: 100 000 one-metre straights in block style (2.8 MB; before the bounds,
/// 32 s and 4.6 GB to be refused for not closing).
inline std::string hundred_thousand_segments() {
  std::string yaml = "name: t\nsegments:\n";
  for (int i = 0; i < 100000; ++i) yaml += "  - straight: {length_m: 1}\n";
  return yaml;
}

/// `n` one-metre straights in flow style: 8000 of them fit under the file size bound.
inline std::string compact_segments(int n) {
  std::string yaml = "name: t\nsegments: [";
  for (int i = 0; i < n; ++i) yaml += "{straight: {length_m: 1}},";
  return yaml + "]\n";
}

/// The oval with 100 000 chicanes in block style.
inline std::string hundred_thousand_chicanes() {
  std::string feats;
  for (int i = 0; i < 100000; ++i) feats += "  - {type: chicane, s_m: 1}\n";
  return oval_with("", feats);
}

/// The oval with `n` chicanes in flow style.
inline std::string compact_chicanes(int n) {
  std::string compact = "  [";
  for (int i = 0; i < n; ++i) compact += "{type: chicane, s_m: 1},";
  return oval_with("", compact + "]\n");
}

/// Two 50 000 km straights: refused by the field's range, never sampled.
inline std::string fifty_million_metre_straight() {
  return R"(name: t
segments:
  - straight: {length_m: 5e7}
  - arc: {radius_m: 8, angle_deg: 180}
  - straight: {length_m: 5e7}
  - arc: {radius_m: 8, angle_deg: 180}
)";
}

/// 9 km that do not close (the end 100 m from the start): refused by the analytic end pose, not
/// by sampling 9 km at 5 cm.
inline std::string open_nine_km_loop() {
  return R"(name: t
segments:
  - straight: {length_m: 4500}
  - arc: {radius_m: 8, angle_deg: 180}
  - straight: {length_m: 4400}
  - arc: {radius_m: 8, angle_deg: 180}
)";
}

/// A chicane whose cones would stand 1e-20 m apart: a loop without end before its bound.
inline std::string tiny_cone_spacing() {
  return oval_with("", "  - {type: chicane, s_m: 10, length_m: 30, shift_m: -3, cone_spacing_m: 1e-20}\n");
}

/// Features a gigametre long.
inline std::string gigametre_jerseys() { return oval_with("", "  - {type: jersey_barriers, s_m: 10, length_m: 1e9}\n"); }
inline std::string gigametre_grass() { return oval_with("", "  - {type: grass, s_m: 10, length_m: 1e9}\n"); }

/// A lane width of 100 000 characters.
inline std::string long_token() { return oval_with("lane_width_m: " + std::string(100000, 'x') + "\n"); }

// --- other inputs ----------------------------------------------------------------------------

/// `prefix`, then `depth` '[' and as many ']', then `suffix`: JSON nested `depth` deep (100 000
/// crashed `eval` and `dataset stats` with SIGSEGV in the recursive parse).
inline std::string deeply_nested_json(const std::string& prefix, std::size_t depth, const std::string& suffix) {
  return prefix + std::string(depth, '[') + std::string(depth, ']') + suffix;
}

/// `header`, a newline, then one line of `bytes` copies of `digit` (a CSV read line by line must
/// refuse it after its line bound, not read it whole).
inline std::string csv_with_huge_line(const std::string& header, std::size_t bytes, char digit = '1') {
  return header + "\n" + std::string(bytes, digit) + "\n";
}

struct LoaderReproducer {
  std::string name;
  std::string yaml;
  /// What its refusal may take on one core: the file-size and count bounds refuse before
  /// yaml-cpp builds a node per item (0.5 s); a flow-style file under the size bound is parsed
  /// whole by yaml-cpp first (200 kB: 2 s); a field out of range, or a loop that does not close,
  /// is refused before any sampling (0.1 s, 0.05 s).
  double budget_s;
};

/// Every reproducer above that is parsed from text (the bench times each; /dev/zero, read from
/// the file system, is timed on its own).
inline std::vector<LoaderReproducer> loader_reproducers() {
  return {{"100 000 segments, block style (2.8 MB)", hundred_thousand_segments(), 0.5},
          {"8 000 segments, flow style (200 kB)", compact_segments(8000), 2.0},
          {"100 000 chicanes, block style", hundred_thousand_chicanes(), 0.5},
          {"8 000 chicanes, flow style", compact_chicanes(8000), 2.0},
          {"two 5e7 m straights", fifty_million_metre_straight(), 0.1},
          {"9 km loop that does not close", open_nine_km_loop(), 0.05},
          {"cones 1e-20 m apart", tiny_cone_spacing(), 0.1},
          {"jersey barriers 1e9 m long", gigametre_jerseys(), 0.1},
          {"grass 1e9 m long", gigametre_grass(), 0.1},
          {"a 100 000-character token", long_token(), 0.5}};
}

}  // namespace sp::test
