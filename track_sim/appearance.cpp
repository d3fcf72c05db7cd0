#include "track_sim/appearance.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

#include "track_sim/rng.h"

namespace sp::sim {

const char* to_string(Weather w) {
  switch (w) {
    case Weather::Clear: return "clear";
    case Weather::Haze: return "haze";
    case Weather::Rain: return "rain";
    case Weather::Wet: return "wet";
  }
  return "clear";
}

Appearance Appearance::draw(std::uint64_t seed) {
  Rng rng(mix_seed(seed, 0xA77E));
  Appearance a;
  a.seed = seed;
  a.sun_elevation_deg = rng.uniform(8.0, 70.0);
  a.sun_azimuth_deg = rng.uniform(0.0, 360.0);
  // Low sun: dimmer and warmer (more blue scattered away), noon: white.
  const double low = std::clamp((30.0 - a.sun_elevation_deg) / 22.0, 0.0, 1.0);
  a.sun_brightness = rng.uniform(0.85, 1.15) - 0.3 * low;
  a.sun_tint_bgr = {1.0 - 0.25 * low, 1.0 - 0.08 * low, 1.0 + 0.06 * low};
  a.shadow_strength = rng.uniform(0.15, 0.6);
  const double w = rng.uniform();
  a.weather = w < 0.5 ? Weather::Clear : w < 0.7 ? Weather::Haze : w < 0.85 ? Weather::Rain : Weather::Wet;
  switch (a.weather) {
    case Weather::Clear: a.haze_density_1pm = rng.uniform(0.0, 0.004); break;
    case Weather::Haze: a.haze_density_1pm = rng.uniform(0.012, 0.03); a.shadow_strength *= 0.4; break;
    case Weather::Rain:
      a.haze_density_1pm = rng.uniform(0.008, 0.02);
      a.wetness = rng.uniform(0.6, 1.0);
      a.rain_streaks = rng.uniform_int(40, 110);
      a.sun_brightness *= 0.7;
      a.shadow_strength *= 0.25;
      break;
    case Weather::Wet:
      a.haze_density_1pm = rng.uniform(0.003, 0.01);
      a.wetness = rng.uniform(0.5, 1.0);
      a.sun_brightness *= 0.85;
      break;
  }
  a.grass_hue_shift = rng.uniform(-1.0, 1.0);
  static constexpr std::array<std::array<double, 3>, 6> kCars{{
      {60, 60, 160}, {150, 90, 40}, {200, 200, 200}, {40, 40, 40}, {60, 140, 60}, {40, 160, 210}}};
  a.lead_colour_bgr = kCars[static_cast<std::size_t>(rng.uniform_int(0, 5))];
  a.exposure = rng.uniform(0.8, 1.25);
  a.noise_sigma = rng.uniform(0.5, 5.0);
  a.pitch_jitter_deg = rng.uniform(0.05, 0.35);
  return a;
}

Appearance Appearance::neutral(std::uint64_t seed) {
  Appearance a;
  a.seed = seed;
  a.noise_sigma = 0.0;
  a.pitch_jitter_deg = 0.0;
  return a;
}

std::string Appearance::to_json() const {
  nlohmann::json j;
  j["seed"] = seed;
  j["sun_elevation_deg"] = sun_elevation_deg;
  j["sun_azimuth_deg"] = sun_azimuth_deg;
  j["sun_brightness"] = sun_brightness;
  j["sun_tint_bgr"] = sun_tint_bgr;
  j["shadow_strength"] = shadow_strength;
  j["weather"] = to_string(weather);
  j["haze_density_1pm"] = haze_density_1pm;
  j["wetness"] = wetness;
  j["rain_streaks"] = rain_streaks;
  j["grass_hue_shift"] = grass_hue_shift;
  j["lead_colour_bgr"] = lead_colour_bgr;
  j["exposure"] = exposure;
  j["noise_sigma"] = noise_sigma;
  j["pitch_jitter_deg"] = pitch_jitter_deg;
  return j.dump();
}

std::string Appearance::validate() const {
  if (!(sun_elevation_deg > 0.0 && sun_elevation_deg <= 90.0)) return "sun_elevation_deg must be in (0, 90]";
  if (!(sun_brightness > 0.0 && sun_brightness < 3.0)) return "sun_brightness must be in (0, 3)";
  if (!(shadow_strength >= 0.0 && shadow_strength <= 1.0)) return "shadow_strength must be in [0, 1]";
  if (!(haze_density_1pm >= 0.0 && haze_density_1pm < 1.0)) return "haze_density_1pm must be in [0, 1)";
  if (!(wetness >= 0.0 && wetness <= 1.0)) return "wetness must be in [0, 1]";
  if (rain_streaks < 0) return "rain_streaks must be >= 0";
  if (!(exposure > 0.0 && exposure < 4.0)) return "exposure must be in (0, 4)";
  if (!(noise_sigma >= 0.0 && noise_sigma < 64.0)) return "noise_sigma must be in [0, 64)";
  if (!(pitch_jitter_deg >= 0.0 && pitch_jitter_deg < 5.0)) return "pitch_jitter_deg must be in [0, 5)";
  return {};
}

}  // namespace sp::sim
