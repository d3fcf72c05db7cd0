#include "app/faults/fault_injector.h"

#include <limits>
#include <stdexcept>

#include "track_sim/rng.h"

namespace sp::app {
namespace {

constexpr std::uint32_t kVehicleSpeedId = 512;  // SP_VEHICLE_SPEED
constexpr std::uint32_t kCarHeartbeatId = 184;  // SP_CAR_HEARTBEAT

}  // namespace

InjectionParams InjectionParams::draw(std::uint64_t seed) {
  sim::Rng rng(sim::mix_seed(seed, 0x1A7EC7));
  InjectionParams p;
  p.override_s = rng.uniform(0.5, 1.5);
  p.obstacle_fraction = rng.uniform(0.7, 0.95);
  return p;
}

double FaultInjector::override_end_s() const {
  return t0_s_ ? *t0_s_ + params_.override_s : std::numeric_limits<double>::infinity();
}

void FaultInjector::install(rt::SimRun& run) {
  if (run.can() == nullptr) throw std::invalid_argument("FaultInjector: the run must be over CAN");
  run.loop().set_input_hook([this](sup::SupervisorInput& in) { edit(in); });
  rt::FaultyBus& rx = run.can()->app_rx();
  switch (spec_.id) {
    case FaultCaseId::kMessageLoss:
      rx.drop(kVehicleSpeedId);
      break;
    case FaultCaseId::kBadCounters:
      rx.skip_counter(kVehicleSpeedId);
      break;
    case FaultCaseId::kHeartbeatLoss:
      rx.drop(kCarHeartbeatId);
      break;
    default:
      break;
  }
}

void FaultInjector::activate(rt::SimRun& run, double t_s) {
  t0_s_ = t_s;
  held_frame_ = previous_.frame;
  held_nets_ = previous_.nets;
  last_seen_sequence_ = previous_.frame.sequence;
  switch (spec_.id) {
    case FaultCaseId::kMessageLoss:
    case FaultCaseId::kBadCounters:
    case FaultCaseId::kHeartbeatLoss:
      run.can()->app_rx().set_active(true);
      break;
    case FaultCaseId::kSpeedDisagreement:
      run.can()->car_faults().wheel_speed_scale = kWheelSpeedScale;
      break;
    case FaultCaseId::kObstacleInStopDistance:
      run.session().scenario().drop_triangle(0);
      break;
    case FaultCaseId::kOperatorBrake:
      run.op().set_script({rt::OverrideKind::kBrake, t_s, 0.5});
      break;
    case FaultCaseId::kOperatorGas:
      run.op().set_script({rt::OverrideKind::kGas, t_s, params_.override_s});
      break;
    case FaultCaseId::kOperatorSteer:
      run.op().set_script({rt::OverrideKind::kSteer, t_s, params_.override_s});
      break;
    default:
      break;
  }
}

void FaultInjector::edit(sup::SupervisorInput& in) {
  if (!t0_s_) {
    previous_ = in;
    return;
  }
  const double since_s = in.t_s - *t0_s_;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  switch (spec_.id) {
    case FaultCaseId::kCameraFreeze:
      in.frame.content_hash = held_frame_.content_hash;
      break;
    case FaultCaseId::kCameraStall:
      in.frame = held_frame_;
      in.nets = held_nets_;  // no frame, no new network output
      break;
    case FaultCaseId::kFrameDrop:
      if (since_s < kFrameDrop_s) {
        in.frame = held_frame_;
        in.nets = held_nets_;
      }
      break;
    case FaultCaseId::kHalfFrameRate:
      if (in.frame.sequence != last_seen_sequence_) {
        last_seen_sequence_ = in.frame.sequence;
        if (++new_frames_ % 2 == 0) held_frame_ = in.frame;  // every other frame arrives
      }
      in.frame = held_frame_;
      break;
    case FaultCaseId::kNanBurst:
      if (since_s < kNanBurst_s) in.nets.target_speed_mps = in.nets.curvature_1pm = nan;
      break;
    case FaultCaseId::kLatencySpike:
      if (since_s < kLatencySpikeLength_s)
        in.nets.speed_stamp_s = in.nets.curvature_stamp_s = in.t_s - kLatencySpikeAge_s;
      break;
    default:
      break;
  }
}

}  // namespace sp::app
