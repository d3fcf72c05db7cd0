// Appearance randomization for the camera renderer: time of day, weather, exposure, sensor
// noise and per-frame pitch jitter, all drawn from one seed. The same seed gives the same
// Appearance on every platform (sp::sim::Rng), hence the same pixels.
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace sp::sim {

enum class Weather { Clear, Haze, Rain, Wet };
const char* to_string(Weather w);

struct Appearance {
  std::uint64_t seed = 0;
  // --- time of day -----------------------------------------------------------------------
  double sun_elevation_deg = 45.0;  ///< 8 (dusk) .. 70 (noon)
  double sun_azimuth_deg = 135.0;   ///< world frame, counter-clockwise from +x
  double sun_brightness = 1.0;      ///< 0.55 .. 1.15, scales direct light
  std::array<double, 3> sun_tint_bgr{1.0, 1.0, 1.0};  ///< warm at low sun
  double shadow_strength = 0.45;    ///< 0 (overcast) .. 0.6: share of light a shadow removes
  // --- weather -----------------------------------------------------------------------------
  Weather weather = Weather::Clear;
  double haze_density_1pm = 0.002;  ///< contrast loss 1 - exp(-d * density)
  double wetness = 0.0;             ///< 0 .. 1: darker asphalt, sky reflections
  int rain_streaks = 0;             ///< streaks drawn per frame
  // --- scene colours ------------------------------------------------------------------------
  double grass_hue_shift = 0.0;     ///< -1 (dry, yellow) .. 1 (lush)
  std::array<double, 3> lead_colour_bgr{60, 60, 160};
  // --- sensor ---------------------------------------------------------------------------------
  double exposure = 1.0;            ///< global gain, 0.8 .. 1.25
  double noise_sigma = 2.0;         ///< Gaussian sensor noise, DN (0..255)
  double pitch_jitter_deg = 0.15;   ///< per-frame camera pitch noise, standard deviation

  /// The randomized appearance of seed `seed`.
  static Appearance draw(std::uint64_t seed);
  /// Clear noon, no noise, no jitter (--no-appearance-random).
  static Appearance neutral(std::uint64_t seed = 0);

  [[nodiscard]] std::string to_json() const;
  /// Empty when usable, else the first problem found.
  [[nodiscard]] std::string validate() const;
};

}  // namespace sp::sim
