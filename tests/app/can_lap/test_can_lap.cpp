// The simulated car drives one lap of the default track while talking to the control side only
// through the virtual CAN bus (speedpilot.dbc frames with counters and checksums): speed, wheel
// speeds, driver input and range up, accel and steer requests down. The expert's target speed
// and curvature stand in for the networks; the supervisor, speed controller and curvature
// limiter are the real ones. Engaged by the driver-input engage button at t = 1 s.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <set>

#include "vehicle_io/can/candump_log.h"
#include "app/faults/can_loop.h"
#include "track_sim/expert_run.h"

namespace sp::app {
namespace {

constexpr std::uint64_t kSeed = 3;
constexpr double kMaxRun_s = 120.0;

sim::SimConfig sim_config() {
  sim::SimConfig c;
  c.seed = kSeed;
  return c;
}

struct LapOverCan {
  std::optional<sim::LapRecord> lap;
  std::uint64_t ticks = 0;
  std::uint64_t ticks_with_timeout = 0;  ///< after start-up, on either side
  std::uint64_t ticks_not_engaged = 0;   ///< after the engage press has gone through
  std::uint64_t supervisor_faults = 0;   ///< ticks with any fault active
  std::uint64_t frames_logged = 0;
  can::BusHealth app_health, car_health;
  std::uint64_t app_encode_failures = 0, car_encode_failures = 0;
  std::uint64_t rx_dropped = 0;
};

LapOverCan drive_one_lap(const sim::Track& track, const std::filesystem::path& log_path) {
  LoopConfig config;
  config.sim = sim_config();
  CanLoop loop(track, config);
  std::ofstream log(log_path);
  can::CandumpWriter writer(log);
  loop.set_tap([&](double t_s, const can::CanFrame& f) { writer.write(t_s, "vcan0", f); });

  LapOverCan r;
  while (!r.lap && loop.session().clock().now_s() < kMaxRun_s) {
    const LoopTick& t = loop.tick();
    ++r.ticks;
    if (t.step.lap_finished) r.lap = t.step.lap_finished;
    if (t.t_s < 0.2) continue;  // first frames of every message still on their way
    if (loop.app().health(t.t_s).any_timed_out() || loop.car().health(t.t_s).any_timed_out())
      ++r.ticks_with_timeout;
    const sup::SupervisorDecision& d = loop.app().last().decision;
    if (d.faults.any()) ++r.supervisor_faults;
    if (t.t_s > config.op.engage_at_s + 0.1 && d.state != sup::State::kEngaged)
      ++r.ticks_not_engaged;
  }
  loop.set_tap(nullptr);
  const double now = loop.session().clock().now_s();
  r.app_health = loop.app().health(now);
  r.car_health = loop.car().health(now);
  r.app_encode_failures = loop.app().node().encode_failures();
  r.car_encode_failures = loop.car().node().encode_failures();
  r.rx_dropped = loop.app_rx().stats().rx_dropped;
  r.frames_logged = writer.lines();
  return r;
}

void expect_clean(const can::BusHealth& h, const char* side) {
  SCOPED_TRACE(side);
  EXPECT_EQ(h.unknown_id, 0u);
  EXPECT_EQ(h.malformed, 0u);
  EXPECT_FALSE(h.any_timed_out());
  for (const can::MessageHealth& m : h.messages) {
    SCOPED_TRACE(m.name);
    EXPECT_EQ(m.counter_errors, 0u);
    EXPECT_EQ(m.checksum_errors, 0u);
    EXPECT_EQ(m.malformed, 0u);
    EXPECT_GT(m.received_ok, 100u);
  }
}

class CanLap : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    track_ = std::make_unique<sim::Track>(sim::Track::load("assets/tracks/test_track.yaml"));
    log_path_ = std::filesystem::temp_directory_path() /
                ("speedpilot_can_lap_" + std::to_string(::getpid()) + ".log");
    result_ = drive_one_lap(*track_, log_path_);
  }
  static void TearDownTestSuite() {
    std::filesystem::remove(log_path_);
    track_.reset();
  }
  static std::unique_ptr<sim::Track> track_;
  static std::filesystem::path log_path_;
  static LapOverCan result_;
};
std::unique_ptr<sim::Track> CanLap::track_;
std::filesystem::path CanLap::log_path_;
LapOverCan CanLap::result_;

TEST_F(CanLap, CompletesOneValidLapWithoutCollision) {
  ASSERT_TRUE(result_.lap.has_value()) << "no lap within " << kMaxRun_s << " s";
  const sim::LapRecord& lap = *result_.lap;
  EXPECT_TRUE(lap.completed);
  EXPECT_TRUE(lap.valid());
  EXPECT_EQ(lap.count(sim::LapEvent::Kind::Collision), 0);
  EXPECT_EQ(lap.count(sim::LapEvent::Kind::OffTrack), 0);
  EXPECT_EQ(lap.count(sim::LapEvent::Kind::BarrierViolation), 0);
  EXPECT_EQ(lap.count(sim::LapEvent::Kind::Takeover), 0);
}

TEST_F(CanLap, StaysEngagedWithNoSupervisorFault) {
  EXPECT_EQ(result_.ticks_not_engaged, 0u);
  EXPECT_EQ(result_.supervisor_faults, 0u);
}

TEST_F(CanLap, NoCounterChecksumOrTimeoutErrorOnEitherSide) {
  EXPECT_EQ(result_.ticks_with_timeout, 0u);
  expect_clean(result_.app_health, "app side");
  expect_clean(result_.car_health, "car side");
  EXPECT_EQ(result_.app_encode_failures, 0u);
  EXPECT_EQ(result_.car_encode_failures, 0u);
  EXPECT_EQ(result_.rx_dropped, 0u);
}

TEST_F(CanLap, LapTimeWithin130PercentOfTheExpertDrivingDirectly) {
  ASSERT_TRUE(result_.lap.has_value());
  sim::ExpertRunOptions direct;
  direct.sim = sim_config();
  const sim::RunSummary expert = sim::run_expert_laps(*track_, direct);
  ASSERT_EQ(expert.laps.size(), 1u);
  ASSERT_TRUE(expert.laps[0].valid());
  const double over_can_s = result_.lap->time_s();
  const double direct_s = expert.laps[0].time_s();
  RecordProperty("lap_over_can_s", std::to_string(over_can_s));
  RecordProperty("lap_expert_direct_s", std::to_string(direct_s));
  EXPECT_LE(over_can_s, 1.3 * direct_s) << "over CAN " << over_can_s << " s, direct " << direct_s;
}

TEST_F(CanLap, CandumpLogOfAllTrafficReadsBack) {
  std::ifstream in(log_path_);
  const std::vector<can::LogEntry> entries = can::read_candump_log(in, log_path_.string());
  ASSERT_EQ(entries.size(), result_.frames_logged);
  // 10 ms messages both ways over the whole run: at least two frames per tick.
  EXPECT_GE(entries.size(), 2 * result_.ticks);
  std::set<std::uint32_t> ids;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    EXPECT_EQ(entries[i].interface, "vcan0");
    if (i > 0) {
      ASSERT_GE(entries[i].stamp_us, entries[i - 1].stamp_us) << "line " << i + 1;
    }
    ids.insert(entries[i].frame.id);
  }
  // Every message of speedpilot.dbc was on the bus (8 ids).
  EXPECT_EQ(ids, (std::set<std::uint32_t>{160, 161, 176, 184, 512, 513, 528, 544}));
}

}  // namespace
}  // namespace sp::app
