// Units used across speedpilot. Everything inside the libraries is SI (m, s, rad, m/s);
// kph appears only at the edges (labels, HUD, reports) and is converted here, in one place.
#pragma once

#include <numbers>

namespace sp {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kGravity_mps2 = 9.80665;

constexpr double kph_to_mps(double kph) { return kph / 3.6; }
constexpr double mps_to_kph(double mps) { return mps * 3.6; }
constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

}  // namespace sp
