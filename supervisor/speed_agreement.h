// Speed-source agreement: the vehicle-state speed and an independent second source must agree
// within max(abs_tolerance, rel_tolerance * larger speed), else after persist_s it is a fault.
//
// Contract: update() once per tick; a non-finite speed on either side counts as disagreement.
#pragma once

#include "supervisor/limits.h"

namespace sp::sup {

class SpeedAgreement {
 public:
  explicit SpeedAgreement(const SpeedAgreementLimits& limits) : limits_(limits) {}

  /// True while the disagreement has lasted at least persist_s (kSpeedDisagreement).
  bool update(double dt_s, double primary_mps, double secondary_mps);

  [[nodiscard]] double disagreement_s() const { return disagree_s_; }

 private:
  SpeedAgreementLimits limits_;
  double disagree_s_ = 0.0;
};

}  // namespace sp::sup
