// The lateral-fault matrix: LateralNet replaced by a wrong steering network, in closed loop, to
// show that the supervisor (its swept-path and corridor guard) catches a wrong steering command
// and not only a wrong speed: each run must end stopped before the corridor is left, with a
// takeover request and 0 collisions.
//
//   bias           the lateral policy's curvature + 0.03 1/m from the injection on
//   mirrored       its curvature with the sign flipped
//   frozen         the curvature at the injection, held
//   random walk    a seeded random walk (steps N(0, 0.004) 1/m per frame, |k| <= 0.12)
//   into cone      pure pursuit onto the nearest obstacle ahead (cone, jersey, triangle) — an
//                  adversary that reads the simulator's object list
// The base policy is the oracle's lateral (or LateralNet with --policy net); the speed is the
// policy's own. The operator is hands-off (the worst case the minimal-risk stop exists for).
//
// Contract: deterministic for (track, case, seed, options).
#pragma once

#include <array>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "runtime/sim/sim_run.h"

namespace sp::app {

enum class LateralFaultId : std::uint8_t { kBias, kMirrored, kFrozen, kRandomWalk, kIntoCone, kCount };

struct LateralFaultSpec {
  LateralFaultId id;
  const char* name;
  const char* injection;
};

inline constexpr std::array<LateralFaultSpec, 5> kLateralFaults{{
    {LateralFaultId::kBias, "constant bias", "curvature + 0.03 1/m"},
    {LateralFaultId::kMirrored, "mirrored sign", "curvature x -1"},
    {LateralFaultId::kFrozen, "frozen output", "curvature held at the injection"},
    {LateralFaultId::kRandomWalk, "random walk", "seeded walk, N(0, 0.004) 1/m per frame, |k| <= 0.12"},
    {LateralFaultId::kIntoCone, "steer into the nearest obstacle", "pure pursuit onto the nearest object ahead"},
}};

struct LateralFaultOptions {
  rt::SimRunOptions run = default_run();
  static rt::SimRunOptions default_run();
  double earliest_injection_s = 5.0;
  double latest_injection_s = 45.0;
  double min_speed_mps = 5.0;
  double observe_s = 40.0;  ///< after the injection, at most
  double stop_hold_s = 1.0; ///< standstill this long ends the run
  /// When set, one CSV row per tick (t, injected yet, pose in the lane, speed, state, lateral
  /// source, the guard's prediction and the binding cap): to see why a case failed.
  std::ostream* trace = nullptr;
};

struct LateralFaultResult {
  LateralFaultId id = LateralFaultId::kBias;
  std::string track;  ///< the track's name
  std::uint64_t seed = 0;
  bool injected = false;
  double t_inject_s = 0.0;
  double v_inject_mps = 0.0;
  int collisions = 0;             ///< after the injection
  bool off_track = false;         ///< an OffTrack lap event after the injection
  bool takeover_requested = false;
  bool fallback_steered = false;  ///< the supervisor handed the wheel to the lateral fallback
  bool stopped = false;           ///< standstill reached (held stop_hold_s)
  double stop_after_s = 0.0;      ///< from the injection
  double max_excursion_m = 0.0;   ///< largest footprint-corner distance from the lane centre
  double corridor_half_width_m = 0.0;
  std::string end_state;
  bool passed = false;
  std::string failure;
};

[[nodiscard]] LateralFaultResult run_lateral_fault(const sim::Track& track, LateralFaultId id, std::uint64_t seed,
                                                   const LateralFaultOptions& options = {});

/// One markdown section: a row per case over the tracks and seeds given.
void write_lateral_fault_section(std::ostream& out, const std::string& title,
                                 const std::vector<LateralFaultResult>& results);

}  // namespace sp::app
