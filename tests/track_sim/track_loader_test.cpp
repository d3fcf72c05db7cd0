#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/test_tracks.h"
#include "track_sim/track.h"
#include "track_sim/track_loader.h"

namespace sp::sim {
namespace {

using ::testing::HasSubstr;

// Parses `yaml` (and builds the geometry) and returns the error it must raise.
TrackFileError refused(const std::string& yaml) {
  try {
    Track t(parse_track_spec(yaml, "bad.yaml"));
  } catch (const TrackFileError& e) {
    return e;
  }
  ADD_FAILURE() << "track was accepted:\n" << yaml;
  return TrackFileError("", 0, "", "");
}

TEST(TrackLoader, LoadsTheDefaultTrack) {
  const TrackSpec s = load_track_spec(test::kDefaultTrack);
  EXPECT_EQ(s.name, "paper_test_track");
  EXPECT_EQ(s.segments.size(), 4u);
  EXPECT_EQ(s.barriers.front().policy, BarrierSpec::Policy::Random);
}

TEST(TrackLoader, MissingFileIsAnError) {
  EXPECT_THROW(load_track_spec("no/such/track.yaml"), TrackFileError);
}

TEST(TrackLoader, UnknownFieldIsRefusedWithLineAndField) {
  const auto e = refused(R"(name: t
lane_width_m: 4.0
segmnets: []
)");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.field(), "segmnets");
  EXPECT_THAT(e.what(), HasSubstr("bad.yaml:3: segmnets: unknown field"));
}

TEST(TrackLoader, BadNumberNamesTheNestedField) {
  const auto e = refused(R"(name: t
segments:
  - straight: {length_m: ten}
)");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.field(), "segments[0].straight.length_m");
  EXPECT_THAT(e.what(), HasSubstr("expected a number, got 'ten'"));
}

TEST(TrackLoader, NegativeRadiusIsRefused) {
  const auto e = refused(R"(name: t
segments:
  - straight: {length_m: 10}
  - arc: {radius_m: -8, angle_deg: 180}
)");
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.field(), "segments[1].arc.radius_m");
  EXPECT_THAT(e.what(), HasSubstr("must be > 0"));
}

TEST(TrackLoader, OpenLoopIsRefusedAtTheLastSegment) {
  const auto e = refused(R"(name: t
segments:
  - straight: {length_m: 60}
  - arc: {radius_m: 8, angle_deg: 180}
  - straight: {length_m: 50}
  - arc: {radius_m: 8, angle_deg: 180}
)");
  EXPECT_EQ(e.line(), 6);
  EXPECT_EQ(e.field(), "segments");
  EXPECT_THAT(e.what(), HasSubstr("do not close the loop"));
}

TEST(TrackLoader, UnknownFeatureTypeAndPolicyAreRefused) {
  auto e = refused(test::oval_yaml("  - {type: tree, s_m: 3}\n"));
  EXPECT_EQ(e.field(), "features[0].type");
  EXPECT_THAT(e.what(), HasSubstr("unknown feature type 'tree'"));
  e = refused(test::oval_yaml("  - {type: barrier, s_m: 30, policy: sometimes}\n"));
  EXPECT_EQ(e.field(), "features[0].policy");
}

TEST(TrackLoader, FeatureOutsideTheLapIsRefusedAtItsLine) {
  const auto e = refused(test::oval_yaml("  - {type: triangle, s_m: 20}\n  - {type: triangle, s_m: 900}\n"));
  EXPECT_EQ(e.line(), 11);
  EXPECT_EQ(e.field(), "triangle.s_m");
  EXPECT_THAT(e.what(), HasSubstr("outside the lap"));
}

TEST(TrackLoader, ScheduleNeedsOrderedWindows) {
  const auto e = refused(test::oval_yaml(R"(  - type: barrier
    s_m: 30
    policy: schedule
    schedule:
      - {close_at_s: 5, open_at_s: 2}
)"));
  EXPECT_EQ(e.field(), "features[0].schedule[0].open_at_s");
  EXPECT_EQ(e.line(), 14);
}

TEST(TrackLoader, MalformedYamlReportsTheParserLine) {
  const auto e = refused("name: t\nsegments: [\n  - {straight: \n");
  EXPECT_GT(e.line(), 0);
  EXPECT_EQ(e.field(), "<yaml>");
}

TEST(TrackLoader, UrbanSpeedsOnly) {
  const auto e = refused("name: t\nspeed_limit_kph: 80\nsegments: []\n");
  EXPECT_EQ(e.field(), "speed_limit_kph");
}

}  // namespace
}  // namespace sp::sim
