#include "supervisor/command_gate.h"

#include <algorithm>
#include <cmath>

namespace sp::sup {
namespace {

double finite_or_zero(double x) { return std::isfinite(x) ? x : 0.0; }

}  // namespace

GateResult gate_command(const SupervisorDecision& d, const ActuatorCommand& proposed,
                        double hold_curvature_1pm, const AccelLimits& envelope) {
  GateResult r;
  const bool accel_ok = std::isfinite(proposed.accel_mps2);
  const bool curv_ok = std::isfinite(proposed.curvature_1pm);
  // Flagged even when nothing is forwarded: a controller producing NaN is broken, and the
  // resulting fault also blocks engagement.
  r.replaced = !accel_ok || !curv_ok;

  if (d.longitudinal_active) {
    // A malformed interval (never produced by Supervisor::step) allows nothing.
    const bool interval_ok = std::isfinite(d.accel.min_mps2) &&
                             std::isfinite(d.accel.max_mps2) &&
                             d.accel.min_mps2 <= d.accel.max_mps2;
    const AccelInterval iv = interval_ok ? d.accel : AccelInterval{0.0, 0.0};
    double a = 0.0;
    if (d.forced_accel_mps2 && std::isfinite(*d.forced_accel_mps2)) {
      a = std::clamp(*d.forced_accel_mps2, envelope.emergency_decel_mps2, 0.0);
      if (interval_ok) a = std::clamp(a, iv.min_mps2, iv.max_mps2);
    } else {
      a = accel_ok ? proposed.accel_mps2 : std::min(0.0, iv.max_mps2);
      a = std::clamp(a, iv.min_mps2, iv.max_mps2);
    }
    a = std::clamp(a, envelope.emergency_decel_mps2, envelope.accel_max_mps2);
    r.command.accel_mps2 = finite_or_zero(a);
  }
  if (d.lateral_active) {
    const double k = curv_ok ? proposed.curvature_1pm : hold_curvature_1pm;
    const double lim =
        std::isfinite(d.curvature_limit_1pm) ? std::abs(d.curvature_limit_1pm) : 0.0;
    r.command.curvature_1pm = finite_or_zero(std::clamp(finite_or_zero(k), -lim, lim));
  }
  return r;
}

}  // namespace sp::sup
