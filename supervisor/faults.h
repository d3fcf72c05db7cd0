// Named fault flags and their classification, as one table.
//
// Contract: every watchdog and input check reports into a FaultSet (a bitmask over Fault).
// Each fault has exactly one severity: a soft fault starts the soft disable (takeover request,
// then minimal-risk stop); a critical fault skips the countdown and brakes to standstill at
// once. Any active fault is also a no-entry condition. kFaultTable is the single source of
// names and severities; faults.cpp static_asserts that it lists every Fault in order.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace sp::sup {

enum class Fault : std::uint8_t {
  // camera frames
  kCameraStale,          ///< newest frame older than stale_age_s
  kCameraFrozen,         ///< identical content hash on frozen_repeats new frames
  kCameraRateLow,        ///< filtered frame rate below min_rate_hz
  kCameraStampInvalid,   ///< frame stamp in the future / non-finite, or sequence went back
  // network outputs
  kSpeedNetNonFinite,    ///< target speed NaN/Inf
  kSpeedNetOutOfRange,   ///< target speed < 0 or above the ceiling
  kSpeedNetLate,         ///< target speed older than late_s
  kLateralNetNonFinite,  ///< curvature NaN/Inf
  kLateralNetOutOfRange, ///< |curvature| above the network bound
  kLateralNetLate,       ///< curvature older than late_s
  // vehicle bus
  kVehicleMsgTimeout,    ///< vehicle-state message older than its timeout
  kHeartbeatLost,        ///< actuator heartbeat older than its timeout
  kCounterErrors,        ///< rolling-counter errors over the leaky-bucket budget
  kChecksumErrors,       ///< checksum errors over the leaky-bucket budget
  kSpeedDisagreement,    ///< two speed sources disagree for longer than persist_s
  // inputs to the supervisor itself
  kTimeInvalid,          ///< dt non-finite, <= 0 or too large, or time went backwards
  kVehicleStateInvalid,  ///< ego speed non-finite or negative
  kScenarioInputInvalid, ///< zone cap, path curvature or obstacle distance NaN / negative
  kControllerNonFinite,  ///< the controller proposed a non-finite command (seen by gate())
  // swept-path guard and liveness
  kObstaclesInputInvalid,  ///< perceived obstacles stale / future / malformed, or missing when required
  kCorridorInputInvalid,   ///< lane corridor stale / future / malformed, or missing when required
  kSweptPathConflict,      ///< the predicted footprint touches an obstacle or leaves the corridor
                           ///< within the stopping horizon (+ request margin)
  kStandstillTimeout,      ///< standing engaged longer than liveness.standstill_timeout_s
  kLaneTrackingError,      ///< the system steers and the car's filtered offset from the lane
                           ///< centre exceeds tracking.max_offset_m
  kCount
};

inline constexpr std::size_t kFaultCount = static_cast<std::size_t>(Fault::kCount);

enum class Severity : std::uint8_t { kSoft, kCritical };

struct FaultInfo {
  Fault fault;
  std::string_view name;
  Severity severity;
};

// Soft: the system can keep the car safe for the takeover countdown (the bad input is held or
// replaced). Critical: the vehicle interface or the supervisor's own inputs cannot be trusted.
inline constexpr std::array<FaultInfo, kFaultCount> kFaultTable = {{
    {Fault::kCameraStale, "camera_stale", Severity::kSoft},
    {Fault::kCameraFrozen, "camera_frozen", Severity::kSoft},
    {Fault::kCameraRateLow, "camera_rate_low", Severity::kSoft},
    {Fault::kCameraStampInvalid, "camera_stamp_invalid", Severity::kSoft},
    {Fault::kSpeedNetNonFinite, "speed_net_nonfinite", Severity::kSoft},
    {Fault::kSpeedNetOutOfRange, "speed_net_out_of_range", Severity::kSoft},
    {Fault::kSpeedNetLate, "speed_net_late", Severity::kSoft},
    {Fault::kLateralNetNonFinite, "lateral_net_nonfinite", Severity::kSoft},
    {Fault::kLateralNetOutOfRange, "lateral_net_out_of_range", Severity::kSoft},
    {Fault::kLateralNetLate, "lateral_net_late", Severity::kSoft},
    {Fault::kVehicleMsgTimeout, "vehicle_msg_timeout", Severity::kCritical},
    {Fault::kHeartbeatLost, "heartbeat_lost", Severity::kCritical},
    {Fault::kCounterErrors, "counter_errors", Severity::kCritical},
    {Fault::kChecksumErrors, "checksum_errors", Severity::kCritical},
    {Fault::kSpeedDisagreement, "speed_disagreement", Severity::kCritical},
    {Fault::kTimeInvalid, "time_invalid", Severity::kCritical},
    {Fault::kVehicleStateInvalid, "vehicle_state_invalid", Severity::kCritical},
    {Fault::kScenarioInputInvalid, "scenario_input_invalid", Severity::kSoft},
    {Fault::kControllerNonFinite, "controller_nonfinite", Severity::kCritical},
    {Fault::kObstaclesInputInvalid, "obstacles_input_invalid", Severity::kSoft},
    {Fault::kCorridorInputInvalid, "corridor_input_invalid", Severity::kSoft},
    {Fault::kSweptPathConflict, "swept_path_conflict", Severity::kSoft},
    {Fault::kStandstillTimeout, "standstill_timeout", Severity::kSoft},
    {Fault::kLaneTrackingError, "lane_tracking_error", Severity::kSoft},
}};


[[nodiscard]] std::string_view fault_name(Fault f);
[[nodiscard]] Severity fault_severity(Fault f);

class FaultSet {
 public:
  constexpr FaultSet() = default;

  constexpr void set(Fault f, bool active = true) {
    const std::uint32_t bit = 1u << static_cast<unsigned>(f);
    bits_ = active ? (bits_ | bit) : (bits_ & ~bit);
  }
  [[nodiscard]] constexpr bool test(Fault f) const {
    return (bits_ >> static_cast<unsigned>(f)) & 1u;
  }
  [[nodiscard]] constexpr bool any() const { return bits_ != 0; }
  [[nodiscard]] constexpr std::uint32_t bits() const { return bits_; }
  constexpr FaultSet& operator|=(FaultSet o) {
    bits_ |= o.bits_;
    return *this;
  }
  [[nodiscard]] constexpr FaultSet minus(FaultSet o) const { return FaultSet(bits_ & ~o.bits_); }
  friend constexpr bool operator==(FaultSet, FaultSet) = default;

  [[nodiscard]] bool any_soft() const;
  [[nodiscard]] bool any_critical() const;
  /// Comma-separated names of the active faults ("" when none), for event details and logs.
  [[nodiscard]] std::string names() const;

 private:
  constexpr explicit FaultSet(std::uint32_t bits) : bits_(bits) {}
  std::uint32_t bits_ = 0;
};

static_assert(kFaultCount <= 32, "FaultSet holds 32 flags");

}  // namespace sp::sup
