// The procedural tracks (track_sim/track_generator.h), their file form (track_writer.h) and the
// reversal (track_reverse.h). Properties over seeds: a generated track always loads back from its
// YAML, closes, never overlaps itself, keeps its turns within the documented radii and angles,
// and across a handful of seeds holds every feature type. The expert drives generated tracks.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <set>
#include <stdexcept>
#include <string>

#include "common/units.h"
#include "support/test_tracks.h"
#include "track_sim/expert_run.h"
#include "track_sim/track.h"
#include "track_sim/track_generator.h"
#include "track_sim/track_loader.h"
#include "track_sim/track_reverse.h"
#include "track_sim/track_shape.h"
#include "track_sim/track_writer.h"

namespace sp::sim {
namespace {

double lap_of(const TrackSpec& s) {
  double l = 0.0;
  for (const Segment& seg : s.segments) l += seg.length_m;
  return l;
}

RC_GTEST_PROP(TrackGenerator, OutputAlwaysLoadsClosesAndNeverOverlaps, ()) {
  const auto seed = *rc::gen::inRange<std::uint64_t>(0, 1000000);
  const TrackSpec spec = generate_track(seed);
  // Through the file form, as `track generate` writes it and `track check` reads it.
  const TrackSpec back = parse_track_spec(track_yaml(spec), "gen.yaml");
  RC_ASSERT(back.segments.size() == spec.segments.size());
  const Track t(back);  // validate_track_spec(): bounds, closure, no overlap; then the geometry
  RC_ASSERT(std::abs(t.length_m() - lap_of(spec)) < 0.05);
  check_closure(back);
  check_no_overlap(back);
  const TrackGenConfig cfg;
  double turning_deg = 0.0;
  bool left = false, right = false;
  for (const Segment& s : back.segments) {
    if (s.kind != Segment::Kind::Arc) continue;
    RC_ASSERT(s.radius_m >= cfg.radius_min_m && s.radius_m <= cfg.radius_max_m);
    const double a = rad_to_deg(s.angle_rad);
    RC_ASSERT(std::abs(a) >= cfg.angle_min_deg - 1e-6 && std::abs(a) <= cfg.angle_max_deg + 1e-6);
    turning_deg += a;
    (a > 0 ? left : right) = true;
  }
  RC_ASSERT(std::abs(std::abs(turning_deg) - 360.0) < 1e-6);
  RC_ASSERT(lap_of(spec) >= cfg.lap_min_m && lap_of(spec) <= cfg.lap_max_m);
  RC_ASSERT(!spec.chicanes.empty());
  // Every jersey block and area corner stands off the asphalt.
  for (const JerseyBlock& b : t.jersey_blocks()) {
    const PathProjection p = t.centreline().project(b.centre);
    const RoadBounds rb = t.road_bounds(p.s_m);
    RC_ASSERT(p.lateral_m > rb.left_m || p.lateral_m < rb.right_m);
  }
  (void)left;
  (void)right;
}

RC_GTEST_PROP(TrackGenerator, AWidthRangeDrawsEachTracksWidthAndTheTrackStillLoadsAndNeverOverlaps, ()) {
  const auto seed = *rc::gen::inRange<std::uint64_t>(0, 1000000);
  TrackGenConfig cfg;
  cfg.lane_width_m = 3.0;
  cfg.lane_width_max_m = 5.0;
  const TrackSpec spec = generate_track(seed, cfg);
  RC_ASSERT(spec.lane_width_m >= 3.0 && spec.lane_width_m <= 5.0);
  RC_ASSERT(std::abs(spec.lane_width_m * 10.0 - std::round(spec.lane_width_m * 10.0)) < 1e-6);
  const TrackSpec back = parse_track_spec(track_yaml(spec), "gen.yaml");
  RC_ASSERT(back.lane_width_m == spec.lane_width_m);
  const Track t(back);
  check_closure(back);
  check_no_overlap(back);
  for (const JerseyBlock& b : t.jersey_blocks()) {
    const PathProjection p = t.centreline().project(b.centre);
    const RoadBounds rb = t.road_bounds(p.s_m);
    RC_ASSERT(p.lateral_m > rb.left_m || p.lateral_m < rb.right_m);
  }
}

/// The options of the steeper-chicanes suite: `--lane-width 3 5 --chicane-shift 2.5 4.8
/// --chicane-ramp 8 12`.
TrackGenConfig steeper_chicanes() {
  TrackGenConfig cfg;
  cfg.lane_width_m = 3.0;
  cfg.lane_width_max_m = 5.0;
  cfg.chicane_shift_min_m = 2.5;
  cfg.chicane_shift_max_m = 4.8;
  cfg.chicane_ramp_min_m = 8.0;
  cfg.chicane_ramp_max_m = 12.0;
  return cfg;
}

RC_GTEST_PROP(TrackGenerator, SteeperChicanesStayInTheirRangesAndTurnTheLaneNoTighterThanTheCarCan, ()) {
  const TrackGenConfig cfg = steeper_chicanes();
  const TrackSpec spec = generate_track(*rc::gen::inRange<std::uint64_t>(0, 1000000), cfg);
  const TrackSpec back = parse_track_spec(track_yaml(spec), "gen.yaml");
  const Track t(back);
  check_closure(back);
  check_no_overlap(back);
  RC_ASSERT(!back.chicanes.empty());
  for (const ChicaneSpec& c : back.chicanes) {
    RC_ASSERT(std::abs(c.shift_m) >= 2.5 - 1e-9 && std::abs(c.shift_m) <= 4.8 + 1e-9);
    RC_ASSERT(c.ramp_m >= 8.0 - 1e-9 && 2 * c.ramp_m <= c.length_m);
    RC_ASSERT(chicane_taper_min_radius_m(c.shift_m, c.ramp_m) >= std::max(back.lane_width_m / 2, cfg.chicane_radius_min_m));
  }
}

TEST(TrackGenerator, SteeperChicaneOptionsDrawOutsideTheDefaultRanges) {
  // Over 20 seeds the options reach shifts and tapers the default never draws.
  TrackGenConfig cfg;
  cfg.chicane_shift_min_m = 3.5;
  cfg.chicane_shift_max_m = 4.8;
  cfg.chicane_ramp_min_m = 8.0;
  cfg.chicane_ramp_max_m = 11.0;
  double widest = 0.0, shortest = 1e9;
  for (std::uint64_t seed = 1; seed <= 20; ++seed)
    for (const ChicaneSpec& c : generate_track(seed, cfg).chicanes) {
      widest = std::max(widest, std::abs(c.shift_m));
      shortest = std::min(shortest, c.ramp_m);
    }
  EXPECT_GT(widest, 4.3);
  EXPECT_LT(shortest, 11.0);
  EXPECT_THROW(([] {
                 TrackGenConfig bad;
                 bad.chicane_shift_min_m = 4.0;
                 bad.chicane_shift_max_m = 3.0;
                 bad.validate();
               }()),
               std::invalid_argument);
}

RC_GTEST_PROP(TrackGenerator, AJerseyRangeDrawsThatManyRunsEachOffTheAsphalt, ()) {
  // --jerseys 3 5: each run is placed where one fits (a crowded track may hold fewer than drawn),
  // never more than the range, and every block stands off the road as in the default config.
  const auto seed = *rc::gen::inRange<std::uint64_t>(0, 1000000);
  TrackGenConfig cfg;
  cfg.jerseys_min = 3;
  cfg.jerseys_max = 5;
  const TrackSpec spec = generate_track(seed, cfg);
  RC_ASSERT(spec.jerseys.size() <= 5u);
  const Track t(parse_track_spec(track_yaml(spec), "gen.yaml"));
  for (const JerseyBlock& b : t.jersey_blocks()) {
    const PathProjection p = t.centreline().project(b.centre);
    const RoadBounds rb = t.road_bounds(p.s_m);
    RC_ASSERT(p.lateral_m > rb.left_m || p.lateral_m < rb.right_m);
  }
}

TEST(TrackGenerator, TheJerseyOptionDrawsMoreRunsAndBadRangesAreRefused) {
  TrackGenConfig more;
  more.jerseys_min = 3;
  more.jerseys_max = 5;
  std::size_t by_default = 0, with_more = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    by_default += generate_track(seed).jerseys.size();
    with_more += generate_track(seed, more).jerseys.size();
  }
  EXPECT_LE(by_default, 40u);  // the default draws 1 or 2 per track
  EXPECT_GE(with_more, 60u);   // at least 3 per track on average: the range is drawn, not ignored
  TrackGenConfig none;
  none.jerseys_min = none.jerseys_max = 0;
  EXPECT_TRUE(generate_track(7, none).jerseys.empty());
  for (const auto& [lo, hi] : {std::pair{-1, 2}, std::pair{3, 2}, std::pair{1, 13}}) {
    TrackGenConfig bad;
    bad.jerseys_min = lo;
    bad.jerseys_max = hi;
    EXPECT_THROW(bad.validate(), std::invalid_argument) << lo << " " << hi;
  }
}

TEST(TrackGenerator, TheChicaneOptionsStillWriteTheShippedSteeperChicanesSuite) {
  // A seed and the options name a track (assets/tracks/heldout/chicanes/README.md).
  const TrackGenConfig cfg = steeper_chicanes();
  for (int seed : {9101, 9104, 9108}) {
    const std::string path = "assets/tracks/heldout/chicanes/gen_" + std::to_string(seed) + ".yaml";
    std::ifstream in(path);
    ASSERT_TRUE(in) << path;
    const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(track_yaml(generate_track(static_cast<std::uint64_t>(seed), cfg),
                         "Generated by `speedpilot track generate --seed " + std::to_string(seed) +
                             " --lane-width 3 5 --chicane-shift 2.5 4.8 --chicane-ramp 8 12` "
                             "(docs/track_format.md, \"Procedural tracks\")."),
              file)
        << path;
  }
}

TEST(TrackGenerator, TheJerseyOptionStillWritesTheShippedJerseySuite) {
  // A seed and the options name a track (assets/tracks/heldout/jerseys/README.md).
  TrackGenConfig cfg;
  cfg.lane_width_m = 3.0;
  cfg.lane_width_max_m = 5.0;
  cfg.jerseys_min = 3;
  cfg.jerseys_max = 5;
  for (int seed : {9201, 9204, 9208}) {
    const std::string path = "assets/tracks/heldout/jerseys/gen_" + std::to_string(seed) + ".yaml";
    std::ifstream in(path);
    ASSERT_TRUE(in) << path;
    const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(track_yaml(generate_track(static_cast<std::uint64_t>(seed), cfg),
                         "Generated by `speedpilot track generate --seed " + std::to_string(seed) +
                             " --lane-width 3 5 --jerseys 3 5` (docs/track_format.md, \"Procedural tracks\")."),
              file)
        << path;
  }
}

TEST(TrackGenerator, TheDefaultConfigStillWritesTheShippedHeldOutTracks) {
  // A seed names a track: the width option must not move the default config's draws.
  for (int seed : {9001, 9007, 9012}) {
    const std::string path = "assets/tracks/heldout/gen_" + std::to_string(seed) + ".yaml";
    std::ifstream in(path);
    ASSERT_TRUE(in) << path;
    const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(track_yaml(generate_track(static_cast<std::uint64_t>(seed)),
                         "Generated by `speedpilot track generate --seed " + std::to_string(seed) +
                             "` (docs/track_format.md, \"Procedural tracks\")."),
              file)
        << path;
  }
}

TEST(TrackGenerator, AWidthRangeGivesEachSeedItsOwnWidthTheSameEveryTime) {
  TrackGenConfig cfg;
  cfg.lane_width_m = 3.0;
  cfg.lane_width_max_m = 5.0;
  std::set<double> widths;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const TrackSpec a = generate_track(seed, cfg);
    EXPECT_EQ(track_yaml(a), track_yaml(generate_track(seed, cfg)));
    widths.insert(a.lane_width_m);
  }
  EXPECT_GE(widths.size(), 8u) << "20 seeds over 21 widths";
  cfg.lane_width_max_m = 3.0;  // a range of one width is that width
  EXPECT_EQ(generate_track(5, cfg).lane_width_m, 3.0);
}

TEST(TrackGenerator, SameSeedSameTrackOtherSeedOtherTrack) {
  for (std::uint64_t seed : {0u, 7u, 9001u}) {
    EXPECT_EQ(track_yaml(generate_track(seed)), track_yaml(generate_track(seed)));
    EXPECT_NE(track_yaml(generate_track(seed)), track_yaml(generate_track(seed + 1)));
  }
}

RC_GTEST_PROP(TrackReverse, ReversedGeneratedTrackLoadsAndReversesBack, ()) {
  const auto seed = *rc::gen::inRange<std::uint64_t>(0, 1000000);
  const TrackSpec spec = generate_track(seed);
  const TrackSpec rev = parse_track_spec(track_yaml(reverse_track(spec)), "rev.yaml");
  const Track t(rev);
  RC_ASSERT(std::abs(t.length_m() - lap_of(spec)) < 0.05);
  const TrackSpec twice = reverse_track(rev);
  RC_ASSERT(twice.chicanes.size() == spec.chicanes.size());
  for (std::size_t i = 0; i < spec.chicanes.size(); ++i) {
    RC_ASSERT(std::abs(twice.chicanes[i].s_m - spec.chicanes[i].s_m) < 1e-6);
    // The writer rounds to 1e-6 (track_writer.h): 3.3000000000000003 comes back as 3.3.
    RC_ASSERT(std::abs(twice.chicanes[i].shift_m - spec.chicanes[i].shift_m) < 1e-6);
  }
}

TEST(TrackGenerator, EveryFeatureTypeTurnDirectionAndChicaneSideAcrossTwentySeeds) {
  std::set<std::string> seen;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const TrackSpec s = generate_track(seed);
    if (!s.barriers.empty()) seen.insert("barrier");
    if (!s.triangles.empty()) seen.insert("triangle");
    if (!s.jerseys.empty()) seen.insert("jersey_barriers");
    if (!s.leads.empty()) seen.insert("lead_vehicle");
    if (!s.zones.empty()) seen.insert("zone");
    for (const auto& c : s.chicanes) seen.insert(c.shift_m > 0 ? "chicane left" : "chicane right");
    for (const auto& a : s.areas) seen.insert(a.kind == AreaSpec::Kind::Grass ? "grass" : "parking");
    for (const auto& seg : s.segments)
      if (seg.kind == Segment::Kind::Arc) seen.insert(seg.angle_rad > 0 ? "left turn" : "right turn");
  }
  EXPECT_THAT(seen, ::testing::IsSupersetOf({"barrier", "triangle", "jersey_barriers", "lead_vehicle", "zone",
                                             "chicane left", "chicane right", "grass", "parking", "left turn",
                                             "right turn"}));
}

TEST(TrackGenerator, LoopsOfBothHandsAndVariedLengths) {
  int ccw = 0, cw = 0;
  double lmin = 1e9, lmax = 0;
  for (std::uint64_t seed = 100; seed < 130; ++seed) {
    const TrackSpec s = generate_track(seed);
    double turning = 0;
    for (const auto& seg : s.segments) turning += seg.kind == Segment::Kind::Arc ? seg.angle_rad : 0.0;
    (turning > 0 ? ccw : cw)++;
    lmin = std::min(lmin, lap_of(s));
    lmax = std::max(lmax, lap_of(s));
  }
  EXPECT_GT(ccw, 5);
  EXPECT_GT(cw, 5);
  EXPECT_GT(lmax - lmin, 100.0);
}

TEST(TrackGenerator, BadConfigIsRefused) {
  TrackGenConfig c;
  c.radius_min_m = 1.0;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = {};
  c.angle_min_deg = 47;
  EXPECT_THROW(generate_track(1, c), std::invalid_argument);
  c = {};
  c.lane_width_max_m = 3.5;  // below lane_width_m
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c.lane_width_max_m = 50.0;  // past the loader's bound
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

TEST(TrackWriter, ShippedTrackRoundTripsThroughYaml) {
  const TrackSpec a = load_track_spec(test::kDefaultTrack);
  const TrackSpec b = parse_track_spec(track_yaml(a), "written.yaml");
  EXPECT_EQ(track_yaml(a), track_yaml(b));
  EXPECT_EQ(b.areas.size(), a.areas.size());
  EXPECT_EQ(b.areas[1].kind, a.areas[1].kind);
  EXPECT_EQ(b.barriers[0].closed_max_s, a.barriers[0].closed_max_s);
}

TEST(TrackReverse, ReversedReplicaIsTheSameRoadDrivenTheOtherWay) {
  const Track fwd = Track::load(test::kDefaultTrack);
  const Track rev(reverse_track(fwd.spec()));
  ASSERT_NEAR(rev.length_m(), fwd.length_m(), 0.01);
  const double lap = fwd.length_m();
  for (double s = 0; s < lap; s += 7.3) {
    // Same point of the world, opposite heading, left and right swapped.
    EXPECT_LT((rev.centreline().point_at(lap - s) - fwd.centreline().point_at(s)).norm(), 0.05) << s;
    const double dh = std::remainder(rev.centreline().heading_at(lap - s) - fwd.centreline().heading_at(s) - kPi, 2 * kPi);
    EXPECT_LT(std::abs(dh), 0.02) << s;
    EXPECT_LT((rev.lane_point(lap - s) - fwd.lane_point(s)).norm(), 0.05) << s;  // the chicane too
  }
  ASSERT_EQ(rev.cones().size(), fwd.cones().size());
  // The clockwise replica turns right.
  for (const Segment& seg : rev.spec().segments)
    if (seg.kind == Segment::Kind::Arc) {
      EXPECT_LT(seg.angle_rad, 0);
    }
  EXPECT_EQ(rev.spec().jerseys[0].side, Side::Left);
  EXPECT_EQ(rev.spec().barriers[0].pivot_side, Side::Left);
}

// The privileged expert drives generated tracks: 2 laps per style, none failed, no collision.
class ExpertOnGenerated : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(ExpertOnGenerated, TwoValidLapsEveryStyle) {
  const Track track(generate_track(GetParam()));
  for (const std::string style : {"calm", "normal", "sporty"}) {
    ExpertRunOptions opt;
    opt.laps = 2;
    opt.sim.seed = 11;
    opt.style = style;
    const RunSummary run = run_expert_laps(track, opt);
    ASSERT_EQ(run.laps.size(), 2u) << style;
    EXPECT_EQ(run.laps_failed(), 0) << style << "\n" << format_lap_table(run);
    EXPECT_EQ(run.count(LapEvent::Kind::Collision), 0) << style;
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, ExpertOnGenerated, ::testing::Values(3u, 17u, 42u));

TEST(TrackGenerator, TheExpertDrivesTheNarrowestAndTheWidestLane) {
  for (double w : {3.0, 5.0}) {
    TrackGenConfig cfg;
    cfg.lane_width_m = w;
    const Track track(generate_track(17, cfg));
    ASSERT_EQ(track.lane_width_m(), w);
    ExpertRunOptions opt;
    opt.laps = 2;
    opt.sim.seed = 11;
    const RunSummary run = run_expert_laps(track, opt);
    EXPECT_EQ(run.laps_failed(), 0) << w << " m\n" << format_lap_table(run);
    EXPECT_EQ(run.count(LapEvent::Kind::Collision), 0) << w;
  }
}

}  // namespace
}  // namespace sp::sim
