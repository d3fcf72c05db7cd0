#include "supervisor/network_watchdog.h"

#include <cmath>

namespace sp::sup {
namespace {

bool late(double t_s, double stamp_s, const NetworkWatchdogLimits& limits) {
  const double age_s = t_s - stamp_s;
  return !(std::isfinite(age_s) && age_s >= -limits.future_tolerance_s && age_s <= limits.late_s);
}

}  // namespace

FaultSet check_network_outputs(double t_s, const NetworkOutputs& out,
                               const NetworkWatchdogLimits& limits) {
  FaultSet f;
  const double v = out.target_speed_mps;
  const double k = out.curvature_1pm;
  f.set(Fault::kSpeedNetNonFinite, !std::isfinite(v));
  f.set(Fault::kSpeedNetOutOfRange, std::isfinite(v) && (v < 0.0 || v > limits.max_target_speed_mps));
  f.set(Fault::kSpeedNetLate, late(t_s, out.speed_stamp_s, limits));
  f.set(Fault::kLateralNetNonFinite, !std::isfinite(k));
  f.set(Fault::kLateralNetOutOfRange, std::isfinite(k) && std::abs(k) > limits.max_curvature_1pm);
  f.set(Fault::kLateralNetLate, late(t_s, out.curvature_stamp_s, limits));
  return f;
}

}  // namespace sp::sup
