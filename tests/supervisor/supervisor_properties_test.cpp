// Properties of the supervisor over random sequences of operator inputs, faults, obstacles
// and controller proposals (rapidcheck). A sequence is a list of episodes (what, when, how
// long, how much) expanded over kTicks supervisor ticks in the closed loop of
// support/harness.h; shrinking removes and shortens episodes.
//
// Each property runs an explicit number of sequences (kCases below): together >= 10 000
// (static_assert), and each property checks that rapidcheck really ran all of them.
//
// Seed: CTest runs this with RC_PARAMS="seed=${SPEEDPILOT_RC_SEED}" (tests/supervisor/
// CMakeLists.txt), so CI is reproducible; a failure prints the seed, and
//   RC_PARAMS="seed=N" build/bin/supervisor_property_tests --gtest_filter=SupProperties.X
// replays it (RC_PARAMS="seed=N verbose_shrinking=1" to watch the shrink).
#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include "support/harness.h"

namespace sp::sup {
namespace {

using test::kTick_s;

enum class What : int {
  kEngage, kCancel, kBrake, kGas, kSteer,                                   // operator
  kCameraFreeze, kCameraStall, kHalfRate, kNetNaN, kNetOutOfRange, kNetLate, // perception
  kMsgLoss, kCounterErrors, kChecksumErrors, kHeartbeatLoss, kSpeedDisagree, // vehicle bus
  kObstacle, kZoneCap, kCurvature,                                          // world
  kControllerNaN, kControllerHuge, kTimeGlitch, kSpeedNaN,                  // bad numbers
  kCone, kDrift, kCorridorStale, kNetStop,                                 // guard, liveness
  kCount
};

struct Episode {
  int what = 0;
  int start = 0;
  int length = 1;
  int param = 0;  // 0..1000, scaled per kind
};

struct Sequence {
  std::vector<Episode> episodes;
  int v0_dmps = 0;          // initial speed, 0.1 m/s units
  bool short_takeover = false;
  bool short_liveness = false;  // liveness bound 0.5 s and a standing start, so that the bound
                                // is reached within kTicks
};

// Printed by rapidcheck for a falsifying sequence.
void showValue(const Sequence& s, std::ostream& os) {
  os << "v0=" << s.v0_dmps * 0.1 << " m/s short_takeover=" << s.short_takeover
     << " short_liveness=" << s.short_liveness << " episodes:";
  for (const Episode& e : s.episodes) {
    os << " {what=" << e.what << " start=" << e.start << " len=" << e.length << " p=" << e.param << "}";
  }
}

constexpr int kTicks = 400;  // 4 s per sequence

rc::Gen<Sequence> gen_sequence() {
  const auto episode = rc::gen::build<Episode>(
      // inRange scales with rapidcheck's size (small first): at full size every kind is equally
      // likely, so that the last kinds of the enum are not starved.
      rc::gen::set(&Episode::what, rc::gen::resize(100, rc::gen::inRange(0, static_cast<int>(What::kCount)))),
      rc::gen::set(&Episode::start, rc::gen::inRange(0, kTicks)),
      rc::gen::set(&Episode::length, rc::gen::inRange(1, 150)),
      rc::gen::set(&Episode::param, rc::gen::inRange(0, 1001)));
  return rc::gen::build<Sequence>(
      rc::gen::set(&Sequence::episodes,
                   rc::gen::mapcat(rc::gen::inRange<std::size_t>(0, 12),
                                   [episode](std::size_t n) {
                                     return rc::gen::container<std::vector<Episode>>(n, episode);
                                   })),
      rc::gen::set(&Sequence::v0_dmps, rc::gen::inRange(0, 140)),
      rc::gen::set(&Sequence::short_takeover, rc::gen::arbitrary<bool>()),
      rc::gen::set(&Sequence::short_liveness, rc::gen::arbitrary<bool>()));
}

// Engage presses are added every 50 ticks (rising edges), so that engaged states are
// explored whatever the random episodes are.
void apply(const Sequence& s, int k, SupervisorInput& in) {
  in.op.engage = (k % 50) < 2;
  for (const Episode& e : s.episodes) {
    // With the short liveness bound, a net asking to stand keeps asking (the endless hold).
    const bool sticky = s.short_liveness && e.what == static_cast<int>(What::kNetStop);
    if (k < e.start || (!sticky && k >= e.start + e.length)) continue;
    const double p = e.param / 1000.0;
    switch (static_cast<What>(e.what)) {
      case What::kEngage: in.op.engage = (k - e.start) % 4 < 2; break;
      case What::kCancel: in.op.cancel = true; break;
      case What::kBrake: in.op.brake_pressed = true; break;
      case What::kGas: in.op.gas_pressed = true; break;
      case What::kSteer: in.op.steer_torque_nm = 4.0 * p - 2.0; break;
      case What::kCameraFreeze: in.frame.content_hash = 7; break;
      case What::kCameraStall: in.frame = test::camera_frame(e.start); break;
      case What::kHalfRate: in.frame = test::camera_frame(k, 10); in.frame.sequence += 5000; break;
      case What::kNetNaN: in.nets.target_speed_mps = std::nan(""); in.nets.curvature_1pm = p > 0.5 ? std::nan("") : 0.0; break;
      case What::kNetOutOfRange: in.nets.target_speed_mps = 100.0 * p - 20.0; in.nets.curvature_1pm = 2.0 * p - 1.0; break;
      case What::kNetLate: in.nets.speed_stamp_s -= p; in.nets.curvature_stamp_s -= p; break;
      case What::kMsgLoss: in.bus.vehicle_msg_age_s = (k - e.start) * kTick_s; break;
      case What::kCounterErrors: in.bus.counter_errors_total = static_cast<std::uint64_t>(k - e.start); break;
      case What::kChecksumErrors: in.bus.checksum_errors_total = static_cast<std::uint64_t>(k - e.start); break;
      case What::kHeartbeatLoss: in.bus.heartbeat_age_s = (k - e.start) * kTick_s; break;
      case What::kSpeedDisagree: in.second_speed_mps = in.vehicle.speed_mps * p + (p > 0.9 ? std::nan("") : 0.0); break;
      case What::kObstacle: in.obstacle_distance_m = 40.0 * p - 2.0; break;
      case What::kZoneCap: in.zone_speed_cap_mps = p > 0.95 ? std::nan("") : 15.0 * p; break;
      case What::kCurvature: in.path_curvature_1pm = p > 0.95 ? std::nan("") : 0.3 * p - 0.15; break;
      case What::kTimeGlitch: in.dt_s = p > 0.5 ? -kTick_s : std::numeric_limits<double>::infinity(); break;
      case What::kSpeedNaN: in.vehicle.speed_mps = std::nan(""); break;
      case What::kNetStop: in.nets.target_speed_mps = 0.0; break;  // the net asks to stand
      case What::kCone:  // a cone on the lane centre 0..30 m ahead, seen by perception
        in.obstacles.valid = true;
        in.obstacles.stamp_s = in.t_s;
        in.obstacles.count = 1;
        in.obstacles.items[0] = {30.0 * p, 0.0, 0.2};
        break;
      case What::kDrift:  // a straight corridor and a lateral net steering off it
      case What::kCorridorStale: {
        in.corridor.valid = true;
        in.corridor.stamp_s = e.what == static_cast<int>(What::kDrift) ? in.t_s : e.start * kTick_s - 1.0;
        in.corridor.half_width_m = 2.3;
        in.corridor.count = kMaxCorridorPoints;
        for (int i = 0; i < kMaxCorridorPoints; ++i) in.corridor.centreline[static_cast<std::size_t>(i)] = {i - 3.0, 0.0};
        if (e.what == static_cast<int>(What::kDrift)) in.nets.curvature_1pm = 0.1 * p - 0.05;
        break;
      }
      case What::kControllerNaN: case What::kControllerHuge: case What::kCount: break;
    }
  }
}

void corrupt(const Sequence& s, int k, ActuatorCommand& cmd) {
  for (const Episode& e : s.episodes) {
    if (k < e.start || k >= e.start + e.length) continue;
    const double p = e.param / 1000.0;
    if (e.what == static_cast<int>(What::kControllerNaN)) {
      (p > 0.5 ? cmd.accel_mps2 : cmd.curvature_1pm) = p > 0.75 ? std::nan("") : -std::numeric_limits<double>::infinity();
    } else if (e.what == static_cast<int>(What::kControllerHuge)) {
      cmd = ActuatorCommand{2e3 * p - 1e3, 20.0 * p - 10.0};
    }
  }
}

SupervisorLimits limits_for(const Sequence& s) {
  SupervisorLimits l;
  if (s.short_takeover) l.takeover.takeover_request_ticks = 80;  // reach the MRM within 4 s (>= the 0.8 s ramp)
  if (s.short_liveness) l.liveness.standstill_timeout_s = 0.5;
  return l;
}

std::vector<test::TraceRow> run(const Sequence& s, const SupervisorLimits& l) {
  Supervisor sup(l);
  test::Plant plant;
  plant.speed_mps = s.short_liveness ? 0.0 : s.v0_dmps * 0.1;  // liveness: start standing
  test::Injector inj;
  inj.inputs = [&](int k, SupervisorInput& in) { apply(s, k, in); };
  inj.proposal = [&](int k, ActuatorCommand& cmd) { corrupt(s, k, cmd); };
  return test::run_loop(sup, plant, 0, kTicks, inj);
}

// Runs `prop` for exactly `cases` sequences (rapidcheck's seed and size settings from
// RC_PARAMS still apply) and checks that all of them ran. This is RC_GTEST_PROP with an
// explicit count: rapidcheck's gtest macro only takes the global max_success.
//
// SPEEDPILOT_PROPERTY_SCALE (a factor in (0, 1], default 1) scales every count down for the slow
// instrumented builds (the coverage and sanitize gates run 0.1); the Release CI run uses the full
// counts, and only a full run checks that the generator reaches every state, stop and bound.
double case_scale() {
  const char* env = std::getenv("SPEEDPILOT_PROPERTY_SCALE");
  if (env == nullptr) return 1.0;
  const double f = std::strtod(env, nullptr);
  return f > 0.0 && f <= 1.0 ? f : 1.0;
}

bool full_run() { return case_scale() == 1.0; }

template <typename T, typename Prop>
void check_cases(int full_cases, rc::Gen<T> gen, Prop prop) {
  const int cases = std::max(1, static_cast<int>(full_cases * case_scale()));
  const auto& config = rc::detail::configuration();
  rc::detail::TestParams params = config.testParams;
  params.maxSuccess = cases;
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  rc::detail::TestMetadata meta;
  meta.id = std::string(info->test_suite_name()) + "/" + info->name();
  meta.description = info->name();
  const auto result = rc::detail::checkProperty(
      rc::detail::toProperty([prop, gen] { prop(*gen); }), meta, params);
  if (result.template is<rc::detail::SuccessResult>()) {
    EXPECT_EQ(result.template get<rc::detail::SuccessResult>().numSuccess, cases)
        << "every requested sequence must have run";
  } else {
    std::ostringstream ss;
    rc::detail::printResultMessage(result, ss);
    FAIL() << "rapidcheck seed=" << params.seed << " (replay: RC_PARAMS=\"seed=" << params.seed
           << "\" " << meta.id << ")\n" << ss.str();
  }
}

template <typename Prop>
void check_sequences(int full_cases, Prop prop) {
  check_cases(full_cases, gen_sequence(), prop);
}

// clang-format off
enum Prop { kInsideLimits, kNotEngagedInactive, kBrakeWins, kCapNoAccel, kStopBrakes,
            kFiniteActuation, kNoAutoReengage, kMrmJerk, kGuardTakeover, kLiveness, kApproach,
            kPropCount };
constexpr int kCases[kPropCount] = {2000, 1500, 1500, 1500, 1500, 1000, 1000, 1000, 500, 1000, 1000};
// clang-format on
static_assert(std::accumulate(std::begin(kCases), std::end(kCases), 0) >= 10000);

TEST(SupProperties, CommandsAlwaysInsideTheLimits) {
  // Also measures how often each state is visited, so that the generator is known to
  // exercise the whole state machine (not just Disengaged).
  std::array<int, kAllStates.size()> sequences_visiting{};
  check_sequences(kCases[kInsideLimits], [&](const Sequence& s) {
    const SupervisorLimits l = limits_for(s);
    std::array<bool, kAllStates.size()> visited{};
    for (const auto& r : run(s, l)) {
      visited[static_cast<std::size_t>(r.d.state)] = true;
      RC_ASSERT(r.cmd.accel_mps2 >= r.d.accel.min_mps2 && r.cmd.accel_mps2 <= r.d.accel.max_mps2);
      RC_ASSERT(r.cmd.accel_mps2 >= l.accel.emergency_decel_mps2);
      RC_ASSERT(r.cmd.accel_mps2 <= l.accel.accel_max_mps2);
      if (!r.d.forced_accel_mps2) RC_ASSERT(r.cmd.accel_mps2 >= l.accel.accel_min_mps2);
      RC_ASSERT(std::abs(r.cmd.curvature_1pm) <= r.d.curvature_limit_1pm);
      RC_ASSERT(r.d.curvature_limit_1pm <= l.speed.max_curvature_1pm);
      RC_ASSERT(r.d.target_speed_mps <= l.speed.global_cap_mps);
    }
    for (std::size_t i = 0; i < visited.size(); ++i) sequences_visiting[i] += visited[i];
  });
  if (!full_run()) return;  // reachability is a property of the full counts
  for (State st : kAllStates) {
    EXPECT_GE(sequences_visiting[static_cast<std::size_t>(st)], kCases[kInsideLimits] / 50)
        << state_name(st) << " visited by too few sequences";
  }
}

TEST(SupProperties, NotEngagedMeansInactiveCommand) {
  check_sequences(kCases[kNotEngagedInactive], [](const Sequence& s) {
    for (const auto& r : run(s, limits_for(s))) {
      if (r.d.state != State::kDisengaged) continue;
      RC_ASSERT(!r.d.longitudinal_active && !r.d.lateral_active && !r.d.forced_accel_mps2);
      RC_ASSERT(r.cmd.accel_mps2 == 0.0 && r.cmd.curvature_1pm == 0.0);
    }
  });
}

TEST(SupProperties, OperatorBrakeAlwaysWinsWithinOneTick) {
  check_sequences(kCases[kBrakeWins], [](const Sequence& s) {
    for (const auto& r : run(s, limits_for(s))) {
      if (!r.in.op.brake_pressed) continue;
      RC_ASSERT(r.d.state == State::kDisengaged);
      RC_ASSERT(r.cmd.accel_mps2 == 0.0);  // the driver's brake pedal acts, nothing opposes it
    }
  });
}

TEST(SupProperties, OverTheCapNoPositiveAcceleration) {
  check_sequences(kCases[kCapNoAccel], [](const Sequence& s) {
    const SupervisorLimits l = limits_for(s);
    for (const auto& r : run(s, l)) {
      if (over_cap(r.true_speed_mps, r.d.caps.effective_mps, l.speed)) {
        RC_ASSERT(r.cmd.accel_mps2 <= 0.0);
      }
    }
  });
}

TEST(SupProperties, InsideTheStopDistanceBrakes) {
  check_sequences(kCases[kStopBrakes], [](const Sequence& s) {
    const SupervisorLimits l = limits_for(s);
    for (const auto& r : run(s, l)) {
      const bool inside = check_stop_distance(r.true_speed_mps, r.in.obstacle_distance_m, l.stop).inside;
      if (inside && r.d.longitudinal_active) {
        RC_ASSERT(r.cmd.accel_mps2 == l.accel.emergency_decel_mps2);
      }
    }
  });
}

TEST(SupProperties, NonFiniteInputNeverReachesActuation) {
  check_sequences(kCases[kFiniteActuation], [](const Sequence& s) {
    int previous_replaced = 0;
    for (const auto& r : run(s, limits_for(s))) {
      RC_ASSERT(std::isfinite(r.cmd.accel_mps2) && std::isfinite(r.cmd.curvature_1pm));
      RC_ASSERT(std::isfinite(r.d.target_speed_mps) && std::isfinite(r.d.target_curvature_1pm));
      const bool bad = !std::isfinite(r.proposed.accel_mps2) || !std::isfinite(r.proposed.curvature_1pm);
      if (previous_replaced) RC_ASSERT(r.d.faults.test(Fault::kControllerNonFinite));
      previous_replaced = bad;
    }
  });
}

TEST(SupProperties, NoAutomaticReEngage) {
  check_sequences(kCases[kNoAutoReengage], [](const Sequence& s) {
    bool engage_button = false;
    for (const auto& r : run(s, limits_for(s))) {
      const bool edge = r.in.op.engage && !engage_button;
      engage_button = r.in.op.engage;
      const bool entered = r.d.state == State::kEngaged && r.prev_state != State::kEngaged;
      if (!entered) continue;
      // Engaged is entered from Disengaged on an engage press, or at the end of an override.
      RC_ASSERT((r.prev_state == State::kDisengaged && edge) || r.prev_state == State::kOverriding);
      RC_ASSERT(!r.d.faults.any());
    }
  });
}

// Soft and critical stops have their own jerk bounds (2.5 and 5 m/s^3): one shared (critical)
// bound let soft stops at 6-6.7 m/s^3 through. Exempt: the emergency brake, and the first tick
// of a stop entered by a critical fault (propulsion is cut to <= 0 at once, documented). A soft
// stop entered from SoftDisabling starts without a step (the soft-disable ramp took positive
// accel away during the countdown).
TEST(SupProperties, MinimalRiskStopIsJerkBoundedPerProfileAndNeverAccelerates) {
  std::array<int, 2> checked_ticks{};  // soft, critical
  check_sequences(kCases[kMrmJerk], [&](const Sequence& s) {
    const SupervisorLimits l = limits_for(s);
    std::optional<double> previous;
    State previous_state = State::kDisengaged;
    for (const auto& r : run(s, l)) {
      const bool mrm = r.d.state == State::kMinimalRiskStop && r.d.longitudinal_active;
      const bool emergency = r.cmd.accel_mps2 == l.accel.emergency_decel_mps2;
      const bool hold = r.d.forced_accel_mps2 == l.accel.accel_min_mps2 && r.d.stop.distance_m < kNoObstacle_m;
      if (mrm) RC_ASSERT(r.cmd.accel_mps2 <= 0.0);
      const bool critical = r.d.mrm_kind == MrmKind::kCritical;
      const double bound = (critical ? l.mrm.critical_jerk_mps3 : l.mrm.soft_jerk_mps3) * l.takeover.tick_s + 1e-9;
      const bool critical_entry = critical && r.prev_state != State::kMinimalRiskStop;
      if (mrm && previous && !emergency && !hold && !critical_entry &&
          (r.prev_state == State::kMinimalRiskStop || previous_state == State::kSoftDisabling)) {
        RC_ASSERT(std::abs(r.cmd.accel_mps2 - *previous) <= bound);
        ++checked_ticks[critical ? 1 : 0];
      }
      const bool sd = r.d.state == State::kSoftDisabling && r.d.longitudinal_active;
      previous = (mrm || sd) && !emergency && !hold ? std::optional<double>(r.cmd.accel_mps2) : std::nullopt;
      previous_state = r.d.state;
    }
  });
  if (!full_run()) return;
  EXPECT_GT(checked_ticks[0], 1000) << "soft stops exercised";
  EXPECT_GT(checked_ticks[1], 1000) << "critical stops exercised";
}

// A swept-path conflict inside the request horizon never leaves the car in normal operation:
// the same tick shows a takeover request (or the operator already has the car).
TEST(SupProperties, SweptPathConflictAlwaysRaisesTheTakeoverRequest) {
  int conflicts = 0;
  check_sequences(kCases[kGuardTakeover], [&](const Sequence& s) {
    for (const auto& r : run(s, limits_for(s))) {
      if (!r.d.faults.test(Fault::kSweptPathConflict)) continue;
      ++conflicts;
      RC_ASSERT(!r.d.engaged);
      RC_ASSERT(r.d.takeover_request || r.d.state == State::kDisengaged);
      RC_ASSERT(r.d.caps.effective_mps <= r.d.caps.swept_path_mps);
    }
  });
  if (full_run()) {
    EXPECT_GT(conflicts, 100) << "the generator must reach the guard";
  }
}

// Liveness: the car never stands engaged (longitudinal axis active) for longer than the bound,
// counted here independently of the supervisor's timer.
TEST(SupProperties, NeverStandsEngagedBeyondTheLivenessBound) {
  int sequences_at_bound = 0;
  check_sequences(kCases[kLiveness], [&](const Sequence& s) {
    const SupervisorLimits l = limits_for(s);
    const int max_ticks = static_cast<int>(l.liveness.standstill_timeout_s / kTick_s) + 1;
    int standing_ticks = 0, longest = 0;
    for (const auto& r : run(s, l)) {
      const double v1 = r.in.vehicle.speed_mps, v2 = r.in.second_speed_mps;
      const bool ok1 = std::isfinite(v1) && v1 >= 0.0, ok2 = std::isfinite(v2) && v2 >= 0.0;
      const double seen = ok1 && ok2 ? std::max(v1, v2) : ok1 ? v1 : ok2 ? v2 : 1e9;
      const bool standing = (r.d.state == State::kEngaged || r.d.state == State::kOverriding) &&
                            r.d.longitudinal_active && seen <= l.mrm.standstill_speed_mps;
      standing_ticks = standing ? standing_ticks + 1 : 0;
      longest = std::max(longest, standing_ticks);
      RC_ASSERT(standing_ticks <= max_ticks);
    }
    if (s.short_liveness && longest >= max_ticks - 1) ++sequences_at_bound;
  });
  if (full_run()) {
    EXPECT_GT(sequences_at_bound, 5) << "some sequences must reach the bound";
  }
}

// An approach to a static obstacle in the lane (a closed barrier, a stopped car), from any
// speed at or under its stop cap, with whatever the controller proposes: piecewise-constant
// proposals in [-1, 3] m/s^2 (full throttle held, coasting, late and weak braking), the 0.3 s
// actuator lag of the plant and rolling resistance 0..0.3 m/s^2. The supervisor alone keeps the
// car out of the emergency distance and stops it before the obstacle's margin: no emergency
// brake, ever. Taking positive acceleration away without braking along the cap (the rule before
// the barrier bound) fails this: rolling resistance falls behind the cap as it closes.
struct Approach {
  int v0_dmps = 0;       // 0.1 m/s
  int d0_dm = 0;         // 0.1 m
  int target_dmps = 0;   // the network's wish, 0.1 m/s
  int resist_cmps2 = 0;  // rolling resistance, 0.01 m/s^2
  std::vector<std::pair<int, int>> proposals;  // {ticks, accel in 0.01 m/s^2}, cycled
};

void showValue(const Approach& a, std::ostream& os) {
  os << "v0=" << a.v0_dmps * 0.1 << " d0=" << a.d0_dm * 0.1 << " target=" << a.target_dmps * 0.1
     << " resist=" << a.resist_cmps2 * 0.01 << " proposals:";
  for (const auto& [ticks, accel] : a.proposals) os << " " << accel * 0.01 << "x" << ticks;
}

rc::Gen<Approach> gen_approach() {
  // Full-size ranges from the first case (inRange scales with rapidcheck's size otherwise).
  const auto in = [](int lo, int hi) { return rc::gen::resize(100, rc::gen::inRange(lo, hi)); };
  const auto piece = rc::gen::pair(in(1, 400), in(-100, 301));
  return rc::gen::build<Approach>(
      rc::gen::set(&Approach::v0_dmps, in(0, 141)),
      rc::gen::set(&Approach::d0_dm, in(16, 801)),
      rc::gen::set(&Approach::target_dmps, in(0, 141)),
      rc::gen::set(&Approach::resist_cmps2, in(0, 31)),
      rc::gen::set(&Approach::proposals, rc::gen::resize(100, rc::gen::nonEmpty(
                                             rc::gen::container<std::vector<std::pair<int, int>>>(piece)))));
}

TEST(SupProperties, ApproachingAnObstacleNeverReachesTheEmergencyDistanceWhateverTheControllerProposes) {
  int braked_by_the_bound = 0, ran = 0;
  check_cases(kCases[kApproach], gen_approach(), [&](const Approach& a) {
    const SupervisorLimits l;
    const double d0 = a.d0_dm * 0.1;
    const double v0 = std::min({a.v0_dmps * 0.1, stop_cap_speed_mps(d0, l.stop), l.speed.global_cap_mps});
    Supervisor sup(l);
    int k = test::engage(sup, v0);
    RC_ASSERT(sup.state() == State::kEngaged);  // under the cap: nothing refuses the engage
    ++ran;
    test::Plant plant;
    plant.speed_mps = v0;
    plant.resist_mps2 = a.resist_cmps2 * 0.01;
    std::size_t piece = 0;
    int piece_ticks = 0, standing_ticks = 0;
    bool bound_braked = false;
    for (int i = 0; i < 12000 && standing_ticks < 100; ++i, ++k) {
      SupervisorInput in = test::healthy_input(k, plant.speed_mps, a.target_dmps * 0.1);
      in.obstacle_distance_m = d0 - plant.distance_m;
      const SupervisorDecision d = sup.step(in);
      RC_ASSERT(!d.stop.inside);
      RC_ASSERT(d.state == State::kEngaged);
      if (++piece_ticks > a.proposals[piece].first) {
        piece = (piece + 1) % a.proposals.size();
        piece_ticks = 1;
      }
      const double proposed = a.proposals[piece].second * 0.01;
      const ActuatorCommand cmd = sup.gate(d, {proposed, 0.0});
      bound_braked = bound_braked || (cmd.accel_mps2 < 0.0 && cmd.accel_mps2 < proposed);
      plant.step(cmd.accel_mps2);
      // Standing (the supervisor's standstill) for 1 s ends the approach: the barrier bound
      // brings the car to the margin along the cap, exponentially at the end.
      standing_ticks = plant.speed_mps <= l.mrm.standstill_speed_mps ? standing_ticks + 1 : 0;
    }
    RC_ASSERT(sup.counters().emergency_brakes == 0u);
    RC_ASSERT(d0 - plant.distance_m >= l.stop.margin_m);
    braked_by_the_bound += bound_braked;
  });
  if (full_run()) {
    EXPECT_GT(braked_by_the_bound, ran / 4) << "the barrier bound must have braked in many approaches";
  }
}

}  // namespace
}  // namespace sp::sup
