#include "supervisor/speed_agreement.h"

#include <algorithm>
#include <cmath>

namespace sp::sup {

bool SpeedAgreement::update(double dt_s, double primary_mps, double secondary_mps) {
  bool disagree = true;
  if (std::isfinite(primary_mps) && std::isfinite(secondary_mps)) {
    const double larger = std::max(std::abs(primary_mps), std::abs(secondary_mps));
    const double tolerance = std::max(limits_.abs_tolerance_mps, limits_.rel_tolerance * larger);
    disagree = std::abs(primary_mps - secondary_mps) > tolerance;
  }
  if (!disagree) {
    disagree_s_ = 0.0;
    return false;
  }
  if (std::isfinite(dt_s) && dt_s > 0.0) disagree_s_ += dt_s;
  constexpr double kEps_s = 1e-9;  // so that 20 x 0.01 s reaches 0.2 s despite rounding
  return disagree_s_ + kEps_s >= limits_.persist_s;
}

}  // namespace sp::sup
