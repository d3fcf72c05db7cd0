// The track file's data model: what a YAML track file says, before geometry is built.
// Schema and units are documented in docs/track_format.md. All s_m values are arc lengths along
// the base centreline, measured from the start/finish line in the direction of travel.
#pragma once

#include <string>
#include <vector>

namespace sp::sim {

enum class Side { Left, Right };

struct Segment {
  enum class Kind { Straight, Arc } kind = Kind::Straight;
  double length_m = 0.0;   ///< straight length
  double radius_m = 0.0;   ///< arc radius (> 0)
  double angle_rad = 0.0;  ///< arc angle, positive turns left
  int line = 0;            ///< 1-based line in the source file, for messages
};

struct BarrierSpec {
  int line = 0;  ///< 1-based line in the source file, for messages
  enum class Policy { Random, Schedule, Open } policy = Policy::Random;
  double s_m = 0.0;
  double stop_gap_m = 3.0;           ///< where a driver stops, measured before the arm
  Side pivot_side = Side::Right;     ///< the post with the stop sign
  double swing_time_s = 2.0;         ///< closed <-> open
  // Random policy: drawn once per lap when the ego comes within trigger_distance_m.
  double close_probability = 0.5;
  double closed_min_s = 3.0;         ///< closed time, counted from the moment it is fully closed
  double closed_max_s = 10.0;
  double trigger_distance_m = 45.0;  ///< far enough that any style can stop comfortably
  // Schedule policy: absolute sim times.
  struct Window {
    double close_at_s = 0.0;
    double open_at_s = 0.0;
  };
  std::vector<Window> schedule;
};

struct ChicaneSpec {
  int line = 0;  ///< 1-based line in the source file, for messages
  double s_m = 0.0;         ///< start of the deviation
  double length_m = 30.0;   ///< total length, ramps included
  double shift_m = 3.0;     ///< lateral shift of the driven lane, positive to the left
  double ramp_m = 10.0;     ///< length of each taper
  double cone_spacing_m = 2.0;
};

struct JerseySpec {
  int line = 0;  ///< 1-based line in the source file, for messages
  double s_m = 0.0;
  double length_m = 20.0;
  Side side = Side::Left;
  double offset_m = 1.0;  ///< gap between the road edge and the barriers
};

struct TriangleSpec {
  int line = 0;  ///< 1-based line in the source file, for messages
  double s_m = 0.0;
  double lateral_m = 0.0;
  double probability = 0.3;   ///< present on a lap with this probability
  double wait_min_s = 3.0;    ///< removed this long after the ego has stopped before it
  double wait_max_s = 8.0;
};

struct LeadVehicleSpec {
  int line = 0;  ///< 1-based line in the source file, for messages
  double probability = 0.3;    ///< present on a lap with this probability
  double start_gap_m = 35.0;   ///< spawned this far ahead of the ego at lap start
  double speed_min_kph = 12.0;
  double speed_max_kph = 22.0;
  double stop_s_m = -1.0;      ///< where it stops for a while (< 0: never)
  double stop_min_s = 2.0;
  double stop_max_s = 5.0;
  double leave_s_m = -1.0;     ///< where it turns off the track (< 0: end of the lap)
};

struct AreaSpec {
  int line = 0;  ///< 1-based line in the source file, for messages
  enum class Kind { Grass, Parking } kind = Kind::Grass;
  double s_m = 0.0;
  double length_m = 10.0;
  Side side = Side::Left;
  double offset_m = 2.0;  ///< gap between the road edge and the area
  double depth_m = 10.0;
};

struct SpeedZone {
  int line = 0;  ///< 1-based line in the source file, for messages
  double s_from_m = 0.0;
  double s_to_m = 0.0;
  double limit_kph = 0.0;
};

struct TrackSpec {
  std::string name;
  std::string source;            ///< file the spec came from (for messages)
  double lane_width_m = 4.0;     ///< asphalt width of the road
  double speed_limit_kph = 40.0;
  double start_x_m = 0.0;
  double start_y_m = 0.0;
  double start_heading_rad = 0.0;
  int checkpoints = 8;           ///< evenly spaced, passed in order
  std::vector<Segment> segments;
  std::vector<SpeedZone> zones;
  std::vector<BarrierSpec> barriers;
  std::vector<ChicaneSpec> chicanes;
  std::vector<JerseySpec> jerseys;
  std::vector<TriangleSpec> triangles;
  std::vector<LeadVehicleSpec> leads;
  std::vector<AreaSpec> areas;
};

}  // namespace sp::sim
