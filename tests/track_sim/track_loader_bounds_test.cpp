// The loader's refusals of what no real track can be, and its upper bounds: each reproducer of
// issues 12 and 15 is refused with FILE:LINE: FIELD: reason by the check that comes before any
// geometry is built (how fast is measured by bench/app/input_refusal_bench, not here).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/hostile_inputs.h"
#include "support/test_tracks.h"
#include "track_sim/track.h"
#include "track_sim/track_loader.h"

namespace sp::sim {
namespace {

using ::testing::HasSubstr;

using test::oval_with;

struct Refusal {
  TrackFileError error{"", 0, "", ""};
};

// Parses `yaml` and builds the geometry; returns the error it must raise.
Refusal refused(const std::string& yaml) {
  try {
    Track t(parse_track_spec(yaml, "bad.yaml"));
  } catch (const TrackFileError& e) {
    return {e};
  }
  ADD_FAILURE() << "track was accepted:\n" << yaml.substr(0, 2000);
  return {};
}

// --- what no real track can be ---------------------------------------------------------------

TEST(TrackLoaderBounds, FigureEightCentrelineIsRefusedAsSelfIntersecting) {
  // Two 270-degree loops of opposite hand joined by straights cross in the middle.
  const auto r = refused(R"(name: eight
segments:
  - straight: {length_m: 20}
  - arc: {radius_m: 10, angle_deg: 270}
  - straight: {length_m: 20}
  - arc: {radius_m: 10, angle_deg: -270}
)");
  EXPECT_THAT(r.error.what(), HasSubstr("the road overlaps itself"));
  EXPECT_THAT(r.error.field(), HasSubstr("segments["));
  EXPECT_GT(r.error.line(), 2);
}

TEST(TrackLoaderBounds, LoopThatWindsTwiceIsRefusedAsSelfOverlapping) {
  // Closed, heading and position, but turning 720 deg: the two circles share the start.
  const auto r = refused(R"(name: t
segments:
  - arc: {radius_m: 10, angle_deg: 360}
  - arc: {radius_m: 12, angle_deg: 360}
)");
  EXPECT_EQ(r.error.field(), "segments[0]");  // the first circle ends where it began
  EXPECT_THAT(r.error.what(), HasSubstr("the road overlaps itself"));
}

TEST(TrackLoaderBounds, ChicaneWideningIntoAnotherPartOfTheRoadIsRefused) {
  // Straights 6 m apart: clear with a 4 m lane (the asphalt edges 2 m apart), overlapping once a
  // chicane shifts the lane 3 m towards the other straight.
  const std::string loop = R"(segments:
  - straight: {length_m: 80}
  - arc: {radius_m: 3, angle_deg: 180}
  - straight: {length_m: 80}
  - arc: {radius_m: 3, angle_deg: 180}
features:
)";
  EXPECT_NO_THROW(Track(parse_track_spec("name: ok\n" + loop + "  []\n", "ok.yaml")));
  const auto r = refused("name: t\n" + loop +
                         "  - {type: chicane, s_m: 20, length_m: 40, shift_m: 3.0, ramp_m: 12}\n");
  EXPECT_THAT(r.error.what(), HasSubstr("the road overlaps itself"));
}

TEST(TrackLoaderBounds, TurnRadiusBelowTheLaneHalfWidthIsRefused) {
  const auto r = refused(R"(name: t
lane_width_m: 4.0
segments:
  - straight: {length_m: 40}
  - arc: {radius_m: 1.5, angle_deg: 180}
  - straight: {length_m: 40}
  - arc: {radius_m: 1.5, angle_deg: 180}
)");
  EXPECT_EQ(r.error.line(), 5);
  EXPECT_EQ(r.error.field(), "segments[1].arc.radius_m");
  EXPECT_THAT(r.error.what(), HasSubstr("below the lane half-width 2 m"));
}

TEST(TrackLoaderBounds, ChicaneTaperTighterThanTheLaneHalfWidthIsRefused) {
  // A taper turns the lane like an arc: a 3 m shift over 2 m turns it at a 0.4 m radius, and the
  // loader held it to no rule at all (ramp_m only had to be > 0).
  const auto r = refused(oval_with("lane_width_m: 4.0\n",
                                   "  - {type: chicane, s_m: 10, length_m: 30, shift_m: 3.0, ramp_m: 2}\n"));
  EXPECT_EQ(r.error.line(), 9);
  EXPECT_EQ(r.error.field(), "chicane.ramp_m");
  EXPECT_THAT(r.error.what(), HasSubstr("below the lane half-width 2 m"));
  EXPECT_THAT(r.error.what(), HasSubstr("a 3 m shift needs ramp_m >= 5.5 m"));
  // The shortest ramp it names is accepted, half a metre less is not; a shift to the right is
  // held to the same rule.
  EXPECT_NO_THROW(Track(parse_track_spec(
      oval_with("", "  - {type: chicane, s_m: 10, length_m: 30, shift_m: -3.0, ramp_m: 5.5}\n"), "ok.yaml")));
  EXPECT_THAT(refused(oval_with("", "  - {type: chicane, s_m: 10, length_m: 30, shift_m: -3.0, ramp_m: 5}\n"))
                  .error.what(),
              HasSubstr("below the lane half-width"));
  // The radius is the lane's: a narrower lane allows a steeper taper.
  EXPECT_NO_THROW(Track(parse_track_spec(
      oval_with("lane_width_m: 2.5\n", "  - {type: chicane, s_m: 10, length_m: 30, shift_m: 3.0, ramp_m: 5}\n"),
      "ok.yaml")));
}

TEST(TrackLoaderBounds, AChicaneAcrossTheStartLineIsRefusedAsSuch) {
  // The oval is 170.265 m: a chicane from s 160 m for 30 m would wrap past the start.
  const auto r = refused(oval_with("", "  - {type: chicane, s_m: 160, length_m: 30, shift_m: 2.5}\n"));
  EXPECT_EQ(r.error.line(), 8);
  EXPECT_EQ(r.error.field(), "chicane.length_m");
  EXPECT_THAT(r.error.what(), HasSubstr("would cross the start line: it ends at s 190 m, the lap is 170.265 m"));
  EXPECT_THAT(r.error.what(), HasSubstr("at most 10.2655 m from s_m 160"));
}

TEST(TrackLoaderBounds, NonIntegerCheckpointsAreRefused) {
  for (const char* v : {"8.5", "8.0", "1e3", "eight", "0x10"}) {
    const auto r = refused(oval_with(std::string("checkpoints: ") + v + "\n"));
    EXPECT_EQ(r.error.line(), 2) << v;
    EXPECT_EQ(r.error.field(), "checkpoints") << v;
    EXPECT_THAT(r.error.what(), HasSubstr("expected an integer")) << v;
  }
}

TEST(TrackLoaderBounds, OverflowingIntegerIsRefused) {
  auto r = refused(oval_with("checkpoints: 99999999999999999999999\n"));
  EXPECT_EQ(r.error.field(), "checkpoints");
  EXPECT_THAT(r.error.what(), HasSubstr("overflows"));
  r = refused(oval_with("checkpoints: 4294967298\n"));  // would wrap to 2 as a 32-bit int
  EXPECT_THAT(r.error.what(), HasSubstr("must be in [2, 1000]"));
}

TEST(TrackLoaderBounds, TwoBillionCheckpointsAreRefusedByTrackCheck) {
  const auto r = refused(oval_with("checkpoints: 2000000000\n"));
  EXPECT_EQ(r.error.line(), 2);
  EXPECT_EQ(r.error.field(), "checkpoints");
  EXPECT_THAT(r.error.what(), HasSubstr("must be in [2, 1000]"));
}

TEST(TrackLoaderBounds, DuplicateKeysAreRefusedAtTheSecondOne) {
  auto r = refused(oval_with("lane_width_m: 4.0\nlane_width_m: 9.0\n"));
  EXPECT_EQ(r.error.line(), 3);
  EXPECT_EQ(r.error.field(), "lane_width_m");
  EXPECT_THAT(r.error.what(), HasSubstr("duplicate key (first given at line 2)"));
  r = refused(oval_with("", "  - {type: triangle, s_m: 20, s_m: 30}\n"));
  EXPECT_EQ(r.error.field(), "features[0].s_m");
  EXPECT_THAT(r.error.what(), HasSubstr("duplicate key"));
}

// --- upper bounds, before any geometry ------------------------------------------------------

TEST(TrackLoaderBounds, HundredThousandSegmentsAreRefusedByTheFileSizeBeforeParsing) {
  // Issue 12's reproducer: 32 s and 4.6 GB before the refusal for not closing.
  const std::string yaml = test::hundred_thousand_segments();
  ASSERT_GT(yaml.size(), kMaxFileBytes);
  EXPECT_THAT(refused(yaml).error.what(), HasSubstr("at most 262144"));
}

TEST(TrackLoaderBounds, EightThousandCompactSegmentsAreRefusedByCountBeforeAnyItemIsRead) {
  const std::string yaml = test::compact_segments(8000);
  ASSERT_LT(yaml.size(), kMaxFileBytes);
  const auto r = refused(yaml);
  EXPECT_EQ(r.error.field(), "segments");
  EXPECT_THAT(r.error.what(), HasSubstr("8000 items, at most 1000"));
}

TEST(TrackLoaderBounds, HundredThousandChicanesAreRefusedBeforeParsing) {
  const std::string yaml = test::hundred_thousand_chicanes();
  ASSERT_GT(yaml.size(), kMaxFileBytes);
  EXPECT_THAT(refused(yaml).error.what(), HasSubstr("at most 262144"));
  const auto r = refused(test::compact_chicanes(8000));
  EXPECT_EQ(r.error.field(), "features");
  EXPECT_THAT(r.error.what(), HasSubstr("at most 1000"));
}

TEST(TrackLoaderBounds, TooManyChicanesAreRefusedByCount) {
  std::string feats;
  for (int i = 0; i < 101; ++i) feats += "  - {type: chicane, s_m: 1, length_m: 1, ramp_m: 0.5}\n";
  const auto r = refused(oval_with("", feats));
  EXPECT_THAT(r.error.what(), HasSubstr("101 chicanes, at most 100"));
}

TEST(TrackLoaderBounds, LongLapIsRefusedAtTheSegmentThatExceedsIt) {
  const auto r = refused(R"(name: t
segments:
  - straight: {length_m: 4000}
  - straight: {length_m: 4000}
  - straight: {length_m: 4000}
  - arc: {radius_m: 8, angle_deg: 360}
)");
  EXPECT_EQ(r.error.line(), 5);
  EXPECT_EQ(r.error.field(), "segments[2]");
  EXPECT_THAT(r.error.what(), HasSubstr("at most 10000 m"));
}

TEST(TrackLoaderBounds, FiftyMillionMetreStraightIsRefusedByItsRange) {
  const auto r = refused(test::fifty_million_metre_straight());
  EXPECT_EQ(r.error.line(), 3);
  EXPECT_EQ(r.error.field(), "segments[0].straight.length_m");
  EXPECT_THAT(r.error.what(), HasSubstr("must be in [0, 5000]"));
}

TEST(TrackLoaderBounds, TinyConeSpacingIsRefusedInsteadOfLoopingForever) {
  const auto r = refused(test::tiny_cone_spacing());
  EXPECT_EQ(r.error.line(), 8);
  EXPECT_EQ(r.error.field(), "chicane.cone_spacing_m");
  EXPECT_THAT(r.error.what(), HasSubstr("must be >= 0.5 m"));
}

TEST(TrackLoaderBounds, GigametreJerseysAndGrassAreRefusedAsLongerThanTheLap) {
  auto r = refused(test::gigametre_jerseys());
  EXPECT_EQ(r.error.field(), "jersey_barriers.length_m");
  EXPECT_THAT(r.error.what(), HasSubstr("longer than the lap"));
  r = refused(test::gigametre_grass());
  EXPECT_EQ(r.error.field(), "area.length_m");
  r = refused(oval_with("", "  - {type: parking, s_m: 10, depth_m: 1e9}\n"));
  EXPECT_EQ(r.error.field(), "area.depth_m");
}

TEST(TrackLoaderBounds, OpenLoopIsRefusedBeforeAnyGeometry) {
  // 9 km that do not close: refused by the analytic end pose, not by sampling 9 km at 5 cm.
  const auto r = refused(test::open_nine_km_loop());
  EXPECT_EQ(r.error.line(), 6);
  EXPECT_THAT(r.error.what(), HasSubstr("do not close the loop: the end is 100.0000"));
}

TEST(TrackLoaderBounds, OverlappingChicanesAreRefused) {
  const auto r = refused(oval_with("", "  - {type: chicane, s_m: 5, length_m: 30, shift_m: 2}\n"
                                       "  - {type: chicane, s_m: 20, length_m: 30, shift_m: 2}\n"));
  EXPECT_EQ(r.error.line(), 9);
  EXPECT_THAT(r.error.what(), HasSubstr("overlaps the chicane at line 8"));
}

TEST(TrackLoaderBounds, HugeFileAndDevZeroAreRefusedWithoutReadingThem) {
  try {
    load_track_spec("/dev/zero");
    ADD_FAILURE() << "/dev/zero was accepted";
  } catch (const TrackFileError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/dev/zero:0: <file>: larger than 262144 bytes"));
  }
}

TEST(TrackLoaderBounds, LongTokensAreCutInMessages) {
  const auto r = refused(test::long_token());
  EXPECT_LT(std::string(r.error.what()).size(), 200u);
  EXPECT_THAT(r.error.what(), HasSubstr("xxx...'"));
}

TEST(TrackLoaderBounds, TheShippedTrackIsInsideEveryBound) {
  EXPECT_NO_THROW(Track::load(test::kDefaultTrack));
}

}  // namespace
}  // namespace sp::sim
