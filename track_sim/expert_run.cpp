#include "track_sim/expert_run.h"

namespace sp::sim {

RunSummary run_expert_laps(const Track& track, const ExpertRunOptions& options) {
  SimSession session(track, options.sim);
  ExpertDriver expert(track, driver_style(options.style), options.sim.vehicle);
  RunSummary run;
  const double dt = options.sim.physics_dt_s;
  const auto decimate = static_cast<std::uint64_t>(std::max(1.0, 0.1 / dt + 0.5));
  while (static_cast<int>(run.laps.size()) < options.laps) {
    const ActuatorCommand cmd = expert.drive(session.ground_truth(), dt);
    StepResult r = session.step(cmd);
    if (session.step_count() % decimate == 0) {
      const VehicleState e = session.world().ego();
      run.trajectory.push_back({session.clock().now_s(), e.pose.x_m, e.pose.y_m, e.speed_mps});
    }
    if (r.lap_finished) {
      run.laps.push_back(*r.lap_finished);
      if (options.on_lap) options.on_lap(run.laps.back());
    }
  }
  return run;
}

}  // namespace sp::sim
