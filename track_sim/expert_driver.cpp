#include "track_sim/expert_driver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "track_sim/powertrain.h"

namespace sp::sim {
namespace {

constexpr double kSpeedGain_1ps = 1.2;      ///< speed error -> acceleration
constexpr double kLagPreview_s = 0.45;      ///< look ahead by ~ actuator lag + margin
constexpr double kStandstillHold_mps2 = -1.5;

}  // namespace

const std::vector<DriverStyle>& driver_styles() {
  static const std::vector<DriverStyle> styles = {
      {"calm", 1.0, 1.5, 1.8, 0.6, 0.85, 2.0, 1.5},
      {"normal", 1.5, 2.0, 2.3, 0.4, 0.95, 1.6, 2.0},
      {"sporty", 2.0, 2.6, 2.9, 0.25, 1.0, 1.2, 2.5},
  };
  return styles;
}

const DriverStyle& driver_style(const std::string& name) {
  for (const DriverStyle& s : driver_styles())
    if (s.name == name) return s;
  std::string known;
  for (const DriverStyle& s : driver_styles()) known += (known.empty() ? "" : ", ") + s.name;
  throw std::invalid_argument("unknown driver style '" + name + "' (known: " + known + ")");
}

ExpertDriver::ExpertDriver(const Track& track, DriverStyle style, const VehicleParams& vehicle)
    : track_(track), style_(std::move(style)), half_length_m_(vehicle.length_m / 2) {
  const Path& c = track_.centreline();
  const std::size_t n = c.size();
  const double ds = c.ds_m();
  profile_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) * ds;
    // The tightest curvature within a car length ahead governs (the car is not a point).
    double k = 0.0;
    for (double d = -1.0; d <= 3.0; d += ds) k = std::max(k, std::abs(track_.lane_curvature_1pm(s + d)));
    const double v_lat = k > 1e-6 ? std::sqrt(style_.lat_accel_mps2 / k) : 1e9;
    profile_[i] = std::min(v_lat, style_.cap_fraction * track_.speed_limit_mps(s));
  }
  // Backward pass, twice around the loop: brake early enough at the comfortable rate.
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t i = n - 1 - k;
      const double next = profile_[(i + 1) % n];
      profile_[i] = std::min(profile_[i], std::sqrt(next * next + 2.0 * style_.decel_mps2 * ds));
    }
  }
}

double ExpertDriver::profile_speed_mps(double s_m) const {
  const Path& c = track_.centreline();
  const auto i = static_cast<std::size_t>(c.wrap(s_m) / c.ds_m()) % profile_.size();
  return profile_[i];
}

double ExpertDriver::hazard_speed_limit(const GroundTruth& truth, const std::vector<Hazard>& seen) {
  const Path& c = track_.centreline();
  const double front_s = truth.ego_s_m + half_length_m_;
  double limit = std::numeric_limits<double>::infinity();
  stop_cause_.clear();
  stop_distance_m_ = std::numeric_limits<double>::infinity();
  // Braking is planned a little below the style's rate, leaving room for the actuator lag.
  const double a = 0.85 * style_.decel_mps2;
  for (const Hazard& h : seen) {
    const double ahead = c.forward_distance(front_s, h.s_m);
    if (ahead < -0.5 || ahead > 90.0) continue;  // behind us, or too far to matter
    double gap = h.stop_gap_m;
    if (h.kind == Hazard::Kind::LeadVehicle) gap += style_.time_gap_s * h.speed_mps;
    const double room = std::max(0.0, ahead - gap - truth.ego.speed_mps * kLagPreview_s * 0.5);
    const double v = std::sqrt(h.speed_mps * h.speed_mps + 2.0 * a * room);
    if (v < limit) {
      limit = v;
      stop_distance_m_ = ahead - gap;
      stop_cause_ = h.kind == Hazard::Kind::Barrier    ? "barrier"
                    : h.kind == Hazard::Kind::Triangle ? "triangle"
                                                       : "lead_vehicle";
    }
  }
  return limit;
}

ActuatorCommand ExpertDriver::drive(const GroundTruth& truth, double dt_s) {
  ActuatorCommand cmd;
  // --- perception with reaction delay ---------------------------------------------------
  seen_.emplace_back(truth.t_s, truth.hazards);
  while (seen_.size() > 1 && seen_[1].first <= truth.t_s - style_.reaction_s) seen_.pop_front();
  const std::vector<Hazard>& seen = seen_.front().second;

  // --- lateral: pure pursuit on the driven lane -----------------------------------------
  const double v = truth.ego.speed_mps;
  const double look = std::clamp(2.5 + 0.35 * v, 3.0, 8.0);
  const Eigen::Vector2d target = track_.lane_point(truth.ego_s_m + look);
  const double dx = target.x() - truth.ego.pose.x_m;
  const double dy = target.y() - truth.ego.pose.y_m;
  const double yaw = truth.ego.pose.yaw_rad;
  const double lx = std::cos(yaw) * dx + std::sin(yaw) * dy;
  const double ly = -std::sin(yaw) * dx + std::cos(yaw) * dy;
  const double d2 = std::max(lx * lx + ly * ly, 1e-6);
  cmd.curvature_1pm = 2.0 * ly / d2;

  // --- longitudinal: speed plan -> acceleration -----------------------------------------
  const double preview_s = truth.ego_s_m + v * kLagPreview_s;
  const double plan = std::min(profile_speed_mps(truth.ego_s_m), profile_speed_mps(preview_s));
  const double hazard = hazard_speed_limit(truth, seen);
  target_mps_ = std::min(plan, hazard);

  double accel = kSpeedGain_1ps * (target_mps_ - v);
  if (hazard < plan && !stop_cause_.empty() && stop_distance_m_ < 0.6 && v < 0.6) {
    accel = kStandstillHold_mps2;  // hold the brake at the stop point
    target_mps_ = 0.0;
  }
  // Stop-point braking needs v^2/(2d); the P law alone brakes too late near the end.
  if (!stop_cause_.empty() && stop_distance_m_ > 0.3 && v > 0.5) {
    const double need = v * v / (2.0 * stop_distance_m_);
    if (need > 0.5 * style_.decel_mps2) accel = std::min(accel, -need);
  }
  accel = std::clamp(accel, -1.6 * style_.decel_mps2, style_.accel_mps2);
  const double max_step = style_.jerk_mps3 * dt_s;
  // Comfort: rate-limit the command, but never delay braking for a stop point.
  if (accel > last_accel_mps2_) accel = std::min(accel, last_accel_mps2_ + max_step);
  else if (stop_cause_.empty()) accel = std::max(accel, last_accel_mps2_ - 2.0 * max_step);
  last_accel_mps2_ = accel;
  cmd.accel_mps2 = accel;
  return cmd;
}

double expert_speed_after(const ExpertDriver& expert, const GroundTruth& truth, double achieved_accel_mps2,
                          double horizon_s, double dt_s, const VehicleParams& vehicle) {
  ExpertDriver e = expert;
  GroundTruth g = truth;
  LongitudinalModel car(vehicle, std::max(0.0, truth.ego.speed_mps), achieved_accel_mps2);
  const long steps = std::lround(horizon_s / dt_s);
  for (long k = 0; k < steps; ++k) {
    const ActuatorCommand cmd = e.drive(g, dt_s);
    const double v0 = g.ego.speed_mps;
    const double v1 = car.step(cmd.accel_mps2, dt_s);
    const double ds = 0.5 * (v0 + v1) * dt_s;
    g.t_s += dt_s;
    g.ego_s_m += ds;
    g.ego.pose.x_m += std::cos(g.ego.pose.yaw_rad) * ds;
    g.ego.pose.y_m += std::sin(g.ego.pose.yaw_rad) * ds;
    g.ego.speed_mps = v1;
    g.ego.accel_mps2 = car.accel_mps2();
    for (Hazard& h : g.hazards)
      if (h.kind == Hazard::Kind::LeadVehicle) h.s_m += h.speed_mps * dt_s;
  }
  return car.speed_mps();
}

}  // namespace sp::sim
