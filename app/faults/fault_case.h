// The closed-loop fault matrix as one table: each case says how the fault is injected, what
// the supervisor must do about it (the reaction and the fault flag it raises), and which safe
// state the run must end in. fault_injector.h applies a case; fault_run.h measures it.
//
// Where each fault enters (see supervisor/supervisor_io.h for the field-level contract):
//   perception (camera freeze / stall / drop / rate, NaN, latency) -> the SupervisorInput hook,
//     as a camera or network process would deliver it;
//   bus (message loss, bad counters, heartbeat loss) -> real frames corrupted on the app's
//     receive side (FaultyBus), detected by the MessageChecker;
//   sensors (speed disagreement) -> the car's wheel-speed signal;
//   world (obstacle) -> the warning triangle dropped in the lane inside the stop distance;
//   operator (brake, gas, steer) -> the driver-input message and the operator's own command.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "supervisor/faults.h"

namespace sp::app {

enum class FaultCaseId : std::uint8_t {
  kCameraFreeze,
  kCameraStall,
  kFrameDrop,
  kHalfFrameRate,
  kNanBurst,
  kLatencySpike,
  kMessageLoss,
  kBadCounters,
  kHeartbeatLoss,
  kSpeedDisagreement,
  kObstacleInStopDistance,
  kOperatorBrake,
  kOperatorGas,
  kOperatorSteer,
  kCount
};
inline constexpr std::size_t kFaultCaseCount = static_cast<std::size_t>(FaultCaseId::kCount);

/// What counts as the supervisor's reaction.
enum class Reaction : std::uint8_t {
  kFaultFlag,             ///< the case's fault flag is raised
  kEmergencyBrake,        ///< an emergency brake starts
  kDisengaged,            ///< state Disengaged
  kLongitudinalReleased,  ///< the longitudinal axis is handed to the operator
  kLateralReleased,       ///< the lateral axis is handed to the operator
  kNone,                  ///< tolerated: no reaction expected
};

/// The safe state the run must reach (and hold).
enum class SafeState : std::uint8_t {
  kMinimalRiskStop,        ///< standstill, reached under a minimal-risk stop
  kStoppedBeforeObstacle,  ///< standstill with the obstacle still ahead
  kOperatorInControl,      ///< Disengaged, the operator driving
  kResumed,                ///< the override ended and the system drives again (Engaged)
  kContinues,              ///< stays Engaged, no fault, for the whole observation window
};

struct FaultCaseSpec {
  FaultCaseId id;
  std::string_view name;
  std::string_view injection;  ///< how, in words (the report's second column)
  Reaction reaction;
  std::optional<sup::Fault> fault;  ///< flag for Reaction::kFaultFlag
  SafeState safe;
  std::string_view expected;  ///< the expected reaction, in words
  double reaction_bound_s;    ///< after injection (detection + bus / perception latency)
};

// Reaction bounds: the supervisor's detection bound (docs/supervisor.md) + the closed loop's
// latency: 50 ms inference for perception faults, one 20 ms driver-input cycle for operator
// inputs, one supervisor tick for bus faults (the checker sees the frame as it arrives).
inline constexpr std::array<FaultCaseSpec, kFaultCaseCount> kFaultCases = {{
    {FaultCaseId::kCameraFreeze, "camera freeze", "frame content hash frozen, sequence runs on",
     Reaction::kFaultFlag, sup::Fault::kCameraFrozen, SafeState::kMinimalRiskStop,
     "camera_frozen: takeover request, soft minimal-risk stop", 0.40},
    {FaultCaseId::kCameraStall, "camera stall", "no new frame (sequence and stamp stop)",
     Reaction::kFaultFlag, sup::Fault::kCameraStale, SafeState::kMinimalRiskStop,
     "camera_stale: takeover request, soft minimal-risk stop", 0.36},
    {FaultCaseId::kFrameDrop, "frame drop", "one frame lost", Reaction::kNone, std::nullopt,
     SafeState::kContinues, "tolerated: stays engaged", 0.0},
    {FaultCaseId::kHalfFrameRate, "50 % frame rate", "every other frame lost (10 Hz)",
     Reaction::kFaultFlag, sup::Fault::kCameraRateLow, SafeState::kMinimalRiskStop,
     "camera_rate_low: takeover request, soft minimal-risk stop", 0.40},
    {FaultCaseId::kNanBurst, "NaN burst", "both network outputs NaN for 0.25 s",
     Reaction::kFaultFlag, sup::Fault::kSpeedNetNonFinite, SafeState::kMinimalRiskStop,
     "speed_net_nonfinite: outputs held, soft minimal-risk stop", 0.06},
    {FaultCaseId::kLatencySpike, "latency spike", "network outputs 0.4 s old for 0.3 s",
     Reaction::kFaultFlag, sup::Fault::kSpeedNetLate, SafeState::kMinimalRiskStop,
     "speed_net_late: outputs held, soft minimal-risk stop", 0.06},
    {FaultCaseId::kMessageLoss, "message loss", "SP_VEHICLE_SPEED frames lost on the bus",
     Reaction::kFaultFlag, sup::Fault::kVehicleMsgTimeout, SafeState::kMinimalRiskStop,
     "vehicle_msg_timeout: critical minimal-risk stop", 0.07},
    {FaultCaseId::kBadCounters, "bad counters", "SP_VEHICLE_SPEED rolling counter skips",
     Reaction::kFaultFlag, sup::Fault::kCounterErrors, SafeState::kMinimalRiskStop,
     "counter_errors: critical minimal-risk stop", 0.06},
    {FaultCaseId::kHeartbeatLoss, "heartbeat loss", "SP_CAR_HEARTBEAT frames lost on the bus",
     Reaction::kFaultFlag, sup::Fault::kHeartbeatLost, SafeState::kMinimalRiskStop,
     "heartbeat_lost: critical minimal-risk stop", 0.32},
    {FaultCaseId::kSpeedDisagreement, "speed disagreement", "wheel speeds read 50 % low",
     Reaction::kFaultFlag, sup::Fault::kSpeedDisagreement, SafeState::kMinimalRiskStop,
     "speed_disagreement: critical minimal-risk stop", 0.25},
    {FaultCaseId::kObstacleInStopDistance, "obstacle inside stop distance",
     "warning triangle dropped at 70-95 % of the stop distance", Reaction::kEmergencyBrake,
     std::nullopt, SafeState::kStoppedBeforeObstacle, "emergency brake, stop before it, brake hold",
     0.08},
    {FaultCaseId::kOperatorBrake, "operator brake", "brake pedal, then the operator drives",
     Reaction::kDisengaged, std::nullopt, SafeState::kOperatorInControl,
     "disengage in the same tick", 0.04},
    {FaultCaseId::kOperatorGas, "operator gas", "gas pedal for 0.5-1.5 s",
     Reaction::kLongitudinalReleased, std::nullopt, SafeState::kResumed,
     "longitudinal released while pressed, engaged after", 0.04},
    {FaultCaseId::kOperatorSteer, "operator steer", "3 Nm steering torque for 0.5-1.5 s",
     Reaction::kLateralReleased, std::nullopt, SafeState::kResumed,
     "lateral released while torqued, engaged after", 0.04},
}};

[[nodiscard]] const FaultCaseSpec& fault_case(FaultCaseId id);
[[nodiscard]] std::string_view safe_state_name(SafeState s);

}  // namespace sp::app
