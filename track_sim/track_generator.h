// Procedural tracks: `speedpilot track generate --seed S`. A random closed loop of turns and
// straights with every kind of feature placed where a real track would have it.
//
// How a loop closes: the turns are drawn first (integer angles in degrees, summing to +-360 so the
// heading closes exactly, with some turns against the loop's direction), then the straights
// between them are solved for: the lengths nearest to drawn ones (least squares) that close the
// position, all >= straight_min_m (an active set: a straight that comes out too short is fixed at
// the minimum and the rest re-solved). A draw that cannot close, is too long or too short, or
// whose road comes near itself (check_no_overlap() with a widened lane, so that other parts of the
// road stay clear_width_m away) is discarded and drawn again.
//
// Features: one or two chicanes (shifting to either side, by config.chicane_shift_*) on long straights, a barrier and a
// triangle on straights with run-up, jersey barriers (config.jerseys_*) and grass / parking areas beside straights
// and on the outside of turns (never on another part of the road), usually a lead vehicle, and
// speed zones. Everything is checked by validate_track_spec() through the Track it builds.
//
// Contract: generate_track(seed) is a pure function of the seed and config (our own Rng), so a
// seed (and the config's lane width range) names a track on every platform. It returns a spec that Track accepts, or throws
// std::runtime_error after max_attempts draws (not seen for the default config).
#pragma once

#include <cstdint>

#include "track_sim/track_spec.h"

namespace sp::sim {

struct TrackGenConfig {
  int turns_min = 4;                 ///< turns in the loop, counter-turns included
  int turns_max = 8;
  double radius_min_m = 8.0;         ///< of the centreline
  double radius_max_m = 25.0;
  int angle_min_deg = 45;
  int angle_max_deg = 180;
  double straight_min_m = 8.0;
  double lap_min_m = 220.0;
  double lap_max_m = 650.0;
  double lane_width_m = 4.0;
  /// > lane_width_m: each track's lane width is drawn in [lane_width_m, lane_width_max_m] (0.1 m
  /// steps) from a stream of its own of the seed, so that the tracks of the default config (one
  /// width) stay what they were. 0: every track is lane_width_m wide.
  double lane_width_max_m = 0.0;
  /// Chicanes: the lane's shift (either side) and each taper's length are drawn in these ranges
  /// (0.1 m / 0.5 m steps). A taper that turns the lane tighter than chicane_radius_min_m or than
  /// the loader allows (lane / 2) is lengthened to the shortest that does not; one that then does
  /// not fit its chicane is drawn again. The defaults draw exactly what the generator always drew
  /// (their tapers turn at 7.6 m or more).
  double chicane_shift_min_m = 2.5;
  double chicane_shift_max_m = 3.5;
  double chicane_ramp_min_m = 12.0;
  double chicane_ramp_max_m = 16.0;
  /// The car turns no tighter than 3.8 m (VehicleParams: 2.6 m wheelbase, 0.6 rad); a 4.4 m shift
  /// over 8.5 m (3.3 m) put the expert off the asphalt.
  double chicane_radius_min_m = 5.0;
  /// Runs of jersey barriers per track, drawn in [jerseys_min, jerseys_max] (each placed beside a
  /// straight or on the outside of a turn where one fits; a crowded track may hold fewer). The
  /// defaults draw exactly what the generator always drew.
  int jerseys_min = 1;
  int jerseys_max = 2;
  double clear_width_m = 10.0;       ///< non-neighbouring parts of the road: centres this far apart
  int max_attempts = 500;

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

TrackSpec generate_track(std::uint64_t seed, const TrackGenConfig& config = {});

}  // namespace sp::sim
