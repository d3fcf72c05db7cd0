// Where a simulated run starts (track_sim/sim_session.h): a little before the line, off centre
// and turned a little, drawn from the seed, and always with the car on the asphalt. Before the
// start was fitted to the road, a 3.0 m lane whose line follows a 10 m hairpin started the car
// with a corner over the edge on 2 laps of 6 (an off-track failed lap before the car had moved).
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "support/test_tracks.h"
#include "track_sim/sim_session.h"
#include "track_sim/track.h"
#include "track_sim/track_generator.h"
#include "track_sim/track_loader.h"

namespace sp::sim {
namespace {

/// An oval whose start line is the exit of a hairpin of `radius_m`: the car starts in the turn.
std::string hairpin_start_yaml(double lane_width_m, double radius_m) {
  const std::string r = std::to_string(radius_m), w = std::to_string(lane_width_m);
  return "name: hairpin_start\nlane_width_m: " + w + "\nsegments:\n" +
         "  - straight: {length_m: 60.0}\n  - arc: {radius_m: " + r + ", angle_deg: 180}\n" +
         "  - straight: {length_m: 60.0}\n  - arc: {radius_m: " + r + ", angle_deg: 180}\n";
}

bool car_on_road(const SimSession& s) {
  const double hint = s.world().ego_s_m();
  const auto corners = s.world().ego_corners();
  return std::all_of(corners.begin(), corners.end(),
                     [&](const Eigen::Vector2d& p) { return s.track().on_road(p, hint); });
}

RC_GTEST_PROP(SimStart, ANarrowLaneStartingInATurnStartsTheCarOnTheAsphalt, ()) {
  const double width = *rc::gen::inRange(28, 36) / 10.0;   // 2.8 .. 3.5 m
  const double radius = *rc::gen::inRange(12, 25) / 2.0;   // 6 .. 12 m
  const Track track(parse_track_spec(hairpin_start_yaml(width, radius), "hairpin_start.yaml"));
  SimConfig cfg;
  cfg.seed = *rc::gen::inRange<std::uint64_t>(0, 1000000);
  cfg.first_lap = *rc::gen::inRange(1, 50);
  const SimSession s(track, cfg);
  RC_ASSERT(car_on_road(s));
  RC_ASSERT(std::abs(s.ground_truth().lateral_m) <= 0.4 + 1e-9);
}

RC_GTEST_PROP(SimStart, EveryGeneratedNarrowTrackStartsTheCarOnTheAsphalt, ()) {
  TrackGenConfig gen;
  gen.lane_width_m = 2.8;
  gen.lane_width_max_m = 3.2;
  const Track track(generate_track(*rc::gen::inRange<std::uint64_t>(0, 100000), gen));
  SimConfig cfg;
  cfg.seed = *rc::gen::inRange<std::uint64_t>(0, 1000000);
  RC_ASSERT(car_on_road(SimSession(track, cfg)));
}

TEST(SimStart, AFourMetreLaneKeepsTheWholeDrawnOffset) {
  // The fit only shrinks an offset that does not fit: on the replica (4 m, the line on a
  // straight) the starts still spread over the drawn +-0.4 m, so recorded data do not move.
  const Track track(load_track_spec(test::kDefaultTrack));
  double widest = 0.0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    SimConfig cfg;
    cfg.seed = seed;
    const SimSession s(track, cfg);
    ASSERT_TRUE(car_on_road(s)) << "seed " << seed;
    widest = std::max(widest, std::abs(s.ground_truth().lateral_m));
  }
  EXPECT_GT(widest, 0.38);
  EXPECT_LE(widest, 0.4 + 1e-9);
}

TEST(SimStart, ATurnTooTightForAnyOffsetStartsOnTheLaneCentre) {
  // A 2.2 m lane round a 1.5 m radius leaves no room off centre: the start is the centre line.
  const Track track(parse_track_spec(hairpin_start_yaml(2.2, 1.5), "tight.yaml"));
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    SimConfig cfg;
    cfg.seed = seed;
    EXPECT_NEAR(SimSession(track, cfg).ground_truth().lateral_m, 0.0, 1e-6) << "seed " << seed;
  }
}

}  // namespace
}  // namespace sp::sim
