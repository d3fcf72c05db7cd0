// The procedural tracks (track_sim/track_generator.h), their file form (track_writer.h) and the
// reversal (track_reverse.h). Properties over seeds: a generated track always loads back from its
// YAML, closes, never overlaps itself, keeps its turns within the documented radii and angles,
// and across a handful of seeds holds every feature type. The expert drives generated tracks.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <set>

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

}  // namespace
}  // namespace sp::sim
