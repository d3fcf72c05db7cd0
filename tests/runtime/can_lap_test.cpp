// The simulated car drives one lap of the default track while talking to the one runtime only
// through the virtual CAN bus (speedpilot.dbc frames with counters and checksums): speed,
// motion, wheel speeds, driver input, range and localisation up, accel and steer requests and
// the app heartbeat down. The oracle policies stand in for the networks; the supervisor, speed
// controller and curvature limiter are the real ones. Engaged by the driver-input engage
// button at t = 1 s.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <set>

#include "vehicle_io/can/candump_log.h"
#include "runtime/sim/sim_run.h"
#include "track_sim/expert_run.h"

namespace sp::rt {
namespace {

constexpr std::uint64_t kSeed = 3;
constexpr double kMaxRun_s = 120.0;

sim::SimConfig sim_config() {
  sim::SimConfig c;
  c.seed = kSeed;
  return c;
}

SimRunOptions run_options() {
  SimRunOptions o;
  o.seed = kSeed;
  o.over_can = true;
  o.camera = "chase";
  o.car.op.engage_at_s = 1.0;
  return o;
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
  const SimRunOptions options = run_options();
  SimRun run(track, options);
  CanSimVehicle& can = *run.can();
  std::ofstream log(log_path);
  can::CandumpWriter writer(log);
  can.set_tap([&](double t_s, const can::CanFrame& f) { writer.write(t_s, "vcan0", f); });

  LapOverCan r;
  while (!r.lap && run.session().clock().now_s() < kMaxRun_s) {
    const double t = run.session().clock().now_s();
    run.tick();
    ++r.ticks;
    if (const auto& l = run.car().last_step().lap_finished) r.lap = l;
    if (t < 0.2) continue;  // first frames of every message still on their way
    if (can.app().health().any_timed_out() || can.gateway().node().health(t).any_timed_out())
      ++r.ticks_with_timeout;
    const sup::SupervisorDecision& d = run.loop().outputs().decision;
    if (d.faults.any()) ++r.supervisor_faults;
    if (t > options.car.op.engage_at_s + 0.1 && d.state != sup::State::kEngaged) ++r.ticks_not_engaged;
  }
  can.set_tap(nullptr);
  const double now = run.session().clock().now_s();
  r.app_health = can.app().health();
  r.car_health = can.gateway().node().health(now);
  r.app_encode_failures = can.app().node().encode_failures();
  r.car_encode_failures = can.gateway().node().encode_failures();
  r.rx_dropped = can.app_rx().stats().rx_dropped;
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
  // Every message of speedpilot.dbc was on the bus (10 ids).
  EXPECT_EQ(ids, (std::set<std::uint32_t>{160, 161, 176, 184, 512, 513, 514, 528, 544, 560}));
}

}  // namespace
}  // namespace sp::rt
