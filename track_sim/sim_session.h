// One simulated run: the Box2D world, the scenario, lap validation and the injected clock,
// stepped together at a fixed physics rate. This is the single place where a step happens,
// so expert runs, recordings, the demo and endurance all see the same world.
//
// Contract: step() advances the clock by exactly config.physics_dt_s. The same track, config
// and seed give bit-identical runs (see tests/track_sim/determinism_test.cpp).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "common/clock.h"
#include "common/vehicle_state.h"
#include "track_sim/lap_validator.h"
#include "track_sim/scenario.h"
#include "track_sim/track.h"
#include "track_sim/world.h"

namespace sp::sim {

struct SimConfig {
  std::uint64_t seed = 1;
  double physics_dt_s = 0.01;      ///< 100 Hz
  /// A lap fails (a stuck or lost car) once it takes longer than max(max_lap_time_s, lap length /
  /// min_mean_lap_speed_mps): 240 s on laps up to 600 m, longer on longer laps (a 1.06 km lap
  /// with a barrier and a stopping lead car takes the expert 237 s).
  double max_lap_time_s = 240.0;
  double min_mean_lap_speed_mps = 2.5;
  bool randomize_start = true;     ///< start offset: a little before the line, off centre
  /// The lap the run begins with: its scenario, its camera appearance and its start offset
  /// (drawn from mix_seed(seed, 0xC0FFEE + first_lap - 1)) are those of lap `first_lap` of the
  /// seed, so one lap is an episode that needs no earlier lap (sharded endurance runs).
  int first_lap = 1;
  /// After a collision, a car that stands still for this long is towed back onto the lane's
  /// centre (a marshal's recovery), so one crash does not end an endurance run.
  double recover_after_s = 3.0;
  VehicleParams vehicle;
};

/// What the privileged expert (and the dataset labels) can know.
struct GroundTruth {
  double t_s = 0.0;
  VehicleState ego;
  double ego_s_m = 0.0;
  double lateral_m = 0.0;        ///< from the driven lane's centre, left positive
  double heading_error_rad = 0.0;
  std::vector<Hazard> hazards;
};

struct StepResult {
  std::vector<Contact> contacts;
  bool recovered = false;  ///< the ego was towed back onto the lane this step
  std::optional<LapRecord> lap_finished;
};

class SimSession {
 public:
  SimSession(const Track& track, const SimConfig& config);

  StepResult step(const ActuatorCommand& cmd);

  [[nodiscard]] GroundTruth ground_truth() const;
  [[nodiscard]] const Track& track() const { return track_; }
  [[nodiscard]] const World& world() const { return world_; }
  [[nodiscard]] World& world() { return world_; }
  [[nodiscard]] Scenario& scenario() { return scenario_; }
  [[nodiscard]] const Scenario& scenario() const { return scenario_; }
  [[nodiscard]] LapValidator& laps() { return laps_; }
  [[nodiscard]] const LapValidator& laps() const { return laps_; }
  [[nodiscard]] const SimClock& clock() const { return clock_; }
  [[nodiscard]] const SimConfig& config() const { return config_; }
  [[nodiscard]] std::uint64_t step_count() const { return steps_; }

 private:
  const Track& track_;
  SimConfig config_;
  SimClock clock_;
  World world_;
  Scenario scenario_;
  LapValidator laps_;
  std::vector<double> last_contact_t_s_;  ///< debounce per object (one event per touch)
  std::vector<std::string> contact_names_;
  double last_front_s_m_ = 0.0;
  double last_collision_t_s_ = -1e9;
  double stuck_since_t_s_ = -1.0;
  std::uint64_t steps_ = 0;
};

}  // namespace sp::sim
