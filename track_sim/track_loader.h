// Parses and validates YAML track files (schema: docs/track_format.md).
//
// Contract: load_track_spec() either returns a spec that passed validate_track_spec(), or throws
// TrackFileError whose message reads "FILE:LINE: FIELD: reason". Unknown and duplicate keys are
// errors, so a typo never silently becomes a default. Cheap checks run first: the file size, then
// every count (segments, features, list items) before its items are read, the lap length while
// the segments are read, and closure and self-overlap on a coarse sampling before any geometry is
// built; so any refusal costs O(file size + kMaxLapLength_m / kShapeStep_m).
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

#include "track_sim/track_spec.h"

namespace sp::sim {

// Upper bounds of a track file (docs/track_format.md, "Bounds"). A real track is far inside them.
inline constexpr std::size_t kMaxFileBytes = 256 * 1024;  ///< 256 KiB of YAML (a 1000-segment track is ~40 KiB)
inline constexpr std::size_t kMaxSegments = 1000;
inline constexpr std::size_t kMaxFeatures = 1000;      ///< items under features:
inline constexpr std::size_t kMaxZones = 100;
inline constexpr std::size_t kMaxScheduleWindows = 100;  ///< per barrier
inline constexpr std::size_t kMaxBarriers = 100;
inline constexpr std::size_t kMaxChicanes = 100;
inline constexpr std::size_t kMaxJerseyRuns = 100;
inline constexpr std::size_t kMaxTriangles = 100;
inline constexpr std::size_t kMaxLeadVehicles = 10;
inline constexpr std::size_t kMaxAreas = 100;
inline constexpr std::size_t kMaxCones = 10000;         ///< summed over all chicanes
inline constexpr double kMaxLapLength_m = 10000.0;
inline constexpr double kMaxStraight_m = 5000.0;
inline constexpr double kMaxRadius_m = 10000.0;
inline constexpr double kMaxArcAngle_deg = 360.0;
inline constexpr double kMinLaneWidth_m = 2.0;
inline constexpr double kMaxLaneWidth_m = 20.0;
inline constexpr int kMaxCheckpoints = 1000;
inline constexpr double kMinConeSpacing_m = 0.5;
inline constexpr double kMaxChicaneShift_m = 10.0;
inline constexpr double kMaxSideOffset_m = 100.0;   ///< jerseys' and areas' offset_m, areas' depth_m
inline constexpr double kMaxFeatureLength_m = 2000.0;  ///< jerseys', areas', chicanes' length_m
inline constexpr double kMaxFeatureTotal_m = 20000.0;  ///< summed over all areas, over all jerseys
inline constexpr double kMaxStartCoordinate_m = 1e5;
inline constexpr double kMaxDuration_s = 3600.0;    ///< closed_s, wait_s, stop_s, swing_time_s
inline constexpr double kMaxScheduleTime_s = 1e6;
inline constexpr double kMaxDistance_m = 1000.0;    ///< stop_gap_m, trigger_distance_m, start_gap_m

class TrackFileError : public std::runtime_error {
 public:
  TrackFileError(const std::string& file, int line, const std::string& field,
                 const std::string& reason);
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] int line() const { return line_; }
  [[nodiscard]] const std::string& field() const { return field_; }

 private:
  std::string file_;
  int line_;
  std::string field_;
};

/// Reads a file. Throws TrackFileError (also for a missing file, line 0).
TrackSpec load_track_spec(const std::string& path);
/// Parses YAML text; `source_name` is used in messages.
TrackSpec parse_track_spec(const std::string& yaml_text, const std::string& source_name);

/// Semantic checks the YAML shape cannot express, valid for a spec from any source (a file, the
/// generator, a reversal): counts and lengths within the bounds above, features on the lap,
/// chicanes apart and with room for their cones, turn radii >= half the lane width, the loop
/// closed and the road clear of itself (track_shape.h). Throws TrackFileError naming the field.
void validate_track_spec(const TrackSpec& spec);

}  // namespace sp::sim
