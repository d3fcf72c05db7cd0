#include "track_sim/lap_validator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sp::sim {
namespace {

constexpr double kMovingAbove_mps = 1.0;   ///< hysteresis for counting stops
constexpr double kStoppedBelow_mps = 0.1;

}  // namespace

const char* to_string(LapEvent::Kind k) {
  switch (k) {
    case LapEvent::Kind::Collision: return "collision";
    case LapEvent::Kind::OffTrack: return "off_track";
    case LapEvent::Kind::BarrierViolation: return "barrier_violation";
    case LapEvent::Kind::Timeout: return "timeout";
    case LapEvent::Kind::StopDistanceViolation: return "stop_distance_violation";
    case LapEvent::Kind::Intervention: return "intervention";
    case LapEvent::Kind::EmergencyBrake: return "emergency_brake";
    case LapEvent::Kind::Takeover: return "takeover";
  }
  return "?";
}

std::optional<LapEvent::Kind> lap_event_kind(const std::string& name) {
  for (LapEvent::Kind k : {LapEvent::Kind::Collision, LapEvent::Kind::OffTrack, LapEvent::Kind::BarrierViolation,
                           LapEvent::Kind::Timeout, LapEvent::Kind::StopDistanceViolation,
                           LapEvent::Kind::Intervention, LapEvent::Kind::EmergencyBrake, LapEvent::Kind::Takeover})
    if (name == to_string(k)) return k;
  return std::nullopt;
}

bool fails_lap(LapEvent::Kind k) {
  return k == LapEvent::Kind::Collision || k == LapEvent::Kind::OffTrack ||
         k == LapEvent::Kind::BarrierViolation || k == LapEvent::Kind::Timeout;
}

bool LapRecord::valid() const {
  return completed && std::none_of(events.begin(), events.end(),
                                   [](const LapEvent& e) { return fails_lap(e.kind); });
}

int LapRecord::count(LapEvent::Kind k) const {
  return static_cast<int>(
      std::count_if(events.begin(), events.end(), [k](const LapEvent& e) { return e.kind == k; }));
}

double lap_time_limit_s(double lap_length_m, double max_lap_time_s, double min_mean_speed_mps) {
  if (!(min_mean_speed_mps > 0)) return max_lap_time_s;
  return std::max(max_lap_time_s, lap_length_m / min_mean_speed_mps);
}

LapValidator::LapValidator(const Track& track, double max_lap_time_s)
    : track_(track), max_lap_time_s_(max_lap_time_s), checkpoints_(track.checkpoint_s()) {}

void LapValidator::start(double t_s, double s_m, int first_lap) {
  if (first_lap < 1) throw std::invalid_argument("LapValidator: first lap " + std::to_string(first_lap) + " < 1");
  started_ = true;
  last_s_m_ = s_m;
  progress_m_ = 0.0;
  // If the ego starts just before the line, the first lap begins when it crosses it.
  const double to_line = track_.centreline().forward_distance(s_m, 0.0);
  lap_origin_m_ = to_line >= 0 ? to_line : to_line + track_.length_m();
  if (lap_origin_m_ > track_.length_m() / 2) lap_origin_m_ -= track_.length_m();
  laps_done_ = first_lap - 1;
  open_lap(t_s);
}

void LapValidator::open_lap(double t_s) {
  current_ = {};
  current_.index = laps_done_ + 1;
  current_.start_t_s = t_s;
  next_cp_ = 0;
}

void LapValidator::add_event(double t_s, LapEvent::Kind kind, const std::string& detail) {
  current_.events.push_back({t_s, kind, detail});
}

void LapValidator::barrier_crossed(double t_s, std::size_t index, bool open) {
  if (!open) add_event(t_s, LapEvent::Kind::BarrierViolation, "barrier#" + std::to_string(index));
}

std::optional<LapRecord> LapValidator::update(const Sample& x) {
  if (!started_) return std::nullopt;
  progress_m_ += track_.centreline().forward_distance(last_s_m_, x.s_m);
  last_s_m_ = x.s_m;
  current_.max_speed_mps = std::max(current_.max_speed_mps, x.speed_mps);

  if (!x.all_corners_on_road && !off_track_)
    add_event(x.t_s, LapEvent::Kind::OffTrack, "s=" + std::to_string(static_cast<int>(x.s_m)) + "m");
  off_track_ = !x.all_corners_on_road;

  if (x.speed_mps > kMovingAbove_mps) moving_ = true;
  if (moving_ && x.speed_mps < kStoppedBelow_mps) {
    moving_ = false;
    ++current_.stops;
  }

  // Ordered checkpoints: the lap's own distance must pass each one in turn.
  const double lap_distance = progress_m_ - lap_origin_m_;
  while (next_cp_ < static_cast<int>(checkpoints_.size()) &&
         lap_distance >= checkpoints_[static_cast<std::size_t>(next_cp_)]) {
    ++next_cp_;
  }
  if (lap_distance < 0) current_.start_t_s = x.t_s;  // still before the line: lap not begun

  if (next_cp_ == static_cast<int>(checkpoints_.size())) {
    current_.completed = true;
    current_.end_t_s = x.t_s;
    LapRecord done = current_;
    ++laps_done_;
    lap_origin_m_ += track_.length_m();
    open_lap(x.t_s);
    return done;
  }
  if (lap_distance >= 0 && x.t_s - current_.start_t_s > max_lap_time_s_) {
    add_event(x.t_s, LapEvent::Kind::Timeout, "lap longer than " +
                                                  std::to_string(std::lround(max_lap_time_s_)) + " s");
    current_.end_t_s = x.t_s;
    LapRecord done = current_;
    ++laps_done_;
    // Restart the count from where the ego is, so one stuck lap does not poison the next.
    lap_origin_m_ = progress_m_;
    open_lap(x.t_s);
    return done;
  }
  return std::nullopt;
}

}  // namespace sp::sim
