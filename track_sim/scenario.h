// Scenario randomization and the dynamic features' behaviour: barrier closings, the warning
// triangle, the lead vehicle. Each lap's plan is drawn from mix_seed(run seed, lap index), so a
// lap's scenario does not depend on what happened in earlier laps, and the same seed gives the
// same run. Time comes in as a parameter.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "track_sim/rng.h"
#include "track_sim/track.h"
#include "track_sim/world.h"

namespace sp::sim {

enum class BarrierState { Open, Closing, Closed, Opening };
const char* to_string(BarrierState s);

/// Something on the lane a driver must stop for or follow; privileged ground truth.
struct Hazard {
  enum class Kind { Barrier, Triangle, LeadVehicle } kind = Kind::Barrier;
  double s_m = 0.0;        ///< centreline arc length of the obstacle's near face
  double speed_mps = 0.0;  ///< its speed along the lane (lead vehicle only)
  double stop_gap_m = 3.0; ///< where to stop, before s_m
};

struct LapPlan {
  struct BarrierPlan {
    bool close = false;
    double closed_s = 0.0;
  };
  struct TrianglePlan {
    bool present = false;
    double wait_s = 0.0;
  };
  struct LeadPlan {
    bool present = false;
    double speed_mps = 0.0;
    double stop_duration_s = 0.0;
  };
  std::vector<BarrierPlan> barriers;
  std::vector<TrianglePlan> triangles;
  std::vector<LeadPlan> leads;
};

class Scenario {
 public:
  Scenario(const Track& track, std::uint64_t seed);

  /// Draws lap `lap`'s plan and sets up what appears at its start.
  void begin_lap(int lap, World& world, double ego_s_m, double t_s);
  /// Advances barrier timers, triangle removal and the lead vehicle's speed profile.
  void step(World& world, double t_s, double ego_s_m, double ego_speed_mps);

  [[nodiscard]] BarrierState barrier_state(std::size_t i) const { return barriers_.at(i).state; }
  [[nodiscard]] const LapPlan& plan() const { return plan_; }
  /// Ground-truth hazards on the lane (closed barriers, present triangles, the lead vehicle).
  [[nodiscard]] std::vector<Hazard> hazards(const World& world) const;

  // Operator actions (demo keys): take effect on the next step.
  void toggle_barrier(std::size_t i);
  void drop_triangle(std::size_t i);

 private:
  struct BarrierRt {
    BarrierState state = BarrierState::Open;
    bool decided = false;
    double closed_since_s = -1.0;
    double closed_for_s = 0.0;
    bool manual = false;    ///< operator override: stays as the operator left it
    bool manual_closed = false;
  };
  struct TriangleRt {
    double stopped_since_s = -1.0;
    double placed_at_s = 0.0;
    double wait_s = 0.0;
  };
  struct LeadRt {
    bool active = false;
    double stop_started_s = -1.0;
    bool stop_done = false;
  };

  void step_barrier(std::size_t i, World& world, double t_s, double ego_s_m);

  const Track& track_;
  std::uint64_t seed_;
  LapPlan plan_;
  std::vector<BarrierRt> barriers_;
  std::vector<TriangleRt> triangles_;
  std::vector<LeadRt> leads_;
};

}  // namespace sp::sim
