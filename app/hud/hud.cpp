#include "app/hud/hud.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>

#include "common/units.h"

namespace sp::hud {

namespace {

const cv::Scalar kWhite(240, 240, 240), kGrey(150, 150, 150), kPanel(35, 35, 35);

void text(cv::Mat& img, const std::string& s, int x, int y, double scale = 0.5, cv::Scalar c = kWhite, int th = 1) {
  cv::putText(img, s, {x, y}, cv::FONT_HERSHEY_SIMPLEX, scale, c, th, cv::LINE_AA);
}

std::string num(const char* fmt, double v) {
  if (!std::isfinite(v)) return "--";
  char buf[48];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

cv::Scalar state_colour(sup::State s) {
  switch (s) {
    case sup::State::kEngaged: return {60, 200, 60};
    case sup::State::kOverriding: return {40, 200, 230};
    case sup::State::kSoftDisabling: return {0, 140, 255};
    case sup::State::kMinimalRiskStop: return {40, 40, 230};
    default: return kGrey;
  }
}

}  // namespace

Hud::Hud(const sim::Track& track, HudConfig config)
    : config_(config), map_(track, sim::MapStyle{4.0, 6.0, 40.0}), trail_(map_.background().clone()) {}

void Hud::observe(const rt::TickRecord& r, const Pose2& ego) {
  const auto& s = r.inputs->supervisor;
  const double t = s.t_s;
  if (r.inputs->tick % 5 == 0) {
    trace_.push_back({t, r.outputs->decision.target_speed_mps, s.vehicle.speed_mps});
    while (!trace_.empty() && trace_.front().t_s < t - config_.chart_window_s) trace_.pop_front();
  }
  if (r.inputs->tick % 10 == 0) {
    // The trajectory is drawn once, incrementally, on a cached copy of the map.
    const Eigen::Vector2d p(ego.x_m, ego.y_m);
    if (have_last_ && (p - last_xy_).norm() < 5.0)
      cv::line(trail_, map_.to_px(last_xy_), map_.to_px(p),
               sim::speed_colour(mps_to_kph(s.vehicle.speed_mps), 40.0), 2, cv::LINE_AA);
    last_xy_ = p;
    have_last_ = true;
  }
  for (const sup::Event& e : r.outputs->decision.events) {
    events_.push_back(num("%6.2f", e.t_s) + "  " + std::string(sup::event_kind_name(e.kind)) + "  " + e.detail);
    while (events_.size() > config_.max_events) events_.pop_front();
  }
}

void Hud::draw_camera(cv::Mat& roi, const rt::SimRun& run) const {
  const cv::Mat& frame = run.loop().frame().image;
  if (frame.empty()) return;
  cv::Mat big;
  cv::resize(frame, big, roi.size(), 0, 0, cv::INTER_LINEAR);
  const cv::Mat mask = run.loop().speed_policy().explain_mask();
  if (!mask.empty()) {
    cv::Mat m8, heat, mask_big;
    cv::resize(mask, mask_big, roi.size());
    mask_big.convertTo(m8, CV_8U, 255.0);
    cv::applyColorMap(m8, heat, cv::COLORMAP_JET);
    cv::addWeighted(big, 0.6, heat, 0.4, 0.0, big);
  }
  big.copyTo(roi);
  text(roi, std::string("camera  policy: ") + run.loop().speed_policy().name() + (mask.empty() ? "" : "  (VisualBackProp)"),
       10, 22, 0.55);
}

void Hud::draw_map(cv::Mat& roi, const rt::SimRun& run) const {
  cv::Mat m = trail_.clone();
  rt::draw_dynamic_objects(m, rt::MapToPixel{&map_, map_.px_per_m(), {}}, run.session());
  const double scale = std::min(double(roi.cols) / m.cols, double(roi.rows) / m.rows);
  cv::Mat fit;
  cv::resize(m, fit, {}, scale, scale, cv::INTER_LINEAR);
  roi.setTo(cv::Scalar(255, 255, 255));
  fit.copyTo(roi(cv::Rect((roi.cols - fit.cols) / 2, (roi.rows - fit.rows) / 2, fit.cols, fit.rows)));
}

void Hud::draw_chart(cv::Mat& roi) const {
  roi.setTo(kPanel);
  text(roi, "speed [kph]:  target (orange)  actual (green)", 10, 20, 0.5);
  const int x0 = 45, y0 = 30, w = roi.cols - 60, h = roi.rows - 55;
  const double vmax = 45.0;
  cv::rectangle(roi, {x0, y0, w, h}, kGrey, 1);
  for (int v = 0; v <= 40; v += 10) {
    const int y = y0 + h - static_cast<int>(h * v / vmax);
    cv::line(roi, {x0, y}, {x0 + w, y}, cv::Scalar(70, 70, 70), 1);
    text(roi, std::to_string(v), 10, y + 4, 0.4, kGrey);
  }
  if (trace_.size() < 2) return;
  const double t1 = trace_.back().t_s, t0 = t1 - config_.chart_window_s;
  auto pt = [&](double t, double v) {
    return cv::Point(x0 + static_cast<int>(w * (t - t0) / config_.chart_window_s),
                     y0 + h - static_cast<int>(h * std::clamp(mps_to_kph(v), 0.0, vmax) / vmax));
  };
  for (std::size_t i = 1; i < trace_.size(); ++i) {
    cv::line(roi, pt(trace_[i - 1].t_s, trace_[i - 1].target_mps), pt(trace_[i].t_s, trace_[i].target_mps),
             cv::Scalar(0, 140, 255), 2, cv::LINE_AA);
    cv::line(roi, pt(trace_[i - 1].t_s, trace_[i - 1].speed_mps), pt(trace_[i].t_s, trace_[i].speed_mps),
             cv::Scalar(60, 200, 60), 2, cv::LINE_AA);
  }
  text(roi, num("-%.0f s", config_.chart_window_s), x0, y0 + h + 18, 0.4, kGrey);
  text(roi, "now", x0 + w - 25, y0 + h + 18, 0.4, kGrey);
}

void Hud::draw_status(cv::Mat& roi, const rt::SimRun& run) const {
  roi.setTo(kPanel);
  const auto& in = run.loop().inputs().supervisor;
  const auto& d = run.loop().outputs().decision;
  int y = 28;
  text(roi, std::string(sup::state_name(d.state)), 12, y, 0.8, state_colour(d.state), 2);
  if (d.takeover_request) text(roi, "TAKE OVER", 260, y, 0.8, cv::Scalar(40, 40, 230), 2);
  y += 26;
  text(roi, "t " + num("%.1f", in.t_s) + " s   lap " + std::to_string(run.session().laps().laps_done() + 1) +
                "   v " + num("%.1f", mps_to_kph(in.vehicle.speed_mps)) + " kph   target " +
                num("%.1f", mps_to_kph(d.target_speed_mps)) + "   cap " + num("%.1f", mps_to_kph(d.caps.effective_mps)) +
                " (" + std::string(sup::cap_source_name(d.caps.binding)) + ")",
       12, y, 0.48);
  y += 22;
  text(roi, "accel " + num("%+.2f", run.car().executed().accel_mps2) + " m/s2   obstacle " +
                num("%.1f", in.obstacle_distance_m) + " m   faults: " + (d.faults.any() ? d.faults.names() : "none"),
       12, y, 0.48, d.faults.any() ? cv::Scalar(0, 140, 255) : kWhite);
  y += 22;
  text(roi, "tree: " + run.loop().active_branch(), 12, y, 0.45, cv::Scalar(230, 200, 120));
  y += 24;
  text(roi, "events", 12, y, 0.45, kGrey);
  for (const std::string& e : events_) {
    y += 18;
    if (y > roi.rows - 28) break;
    text(roi, e.substr(0, 80), 12, y, 0.42);
  }
  text(roi, "keys: e engage  b brake  g gas  a/d steer  c cancel  o barrier  t triangle  q quit", 12, roi.rows - 10,
       0.42, kGrey);
}

cv::Mat Hud::draw(const rt::SimRun& run) const {
  cv::Mat img(config_.height_px, config_.width_px, CV_8UC3, kPanel);
  const int cam_w = 640, cam_h = 480;
  cv::Mat cam = img(cv::Rect(0, 0, cam_w, cam_h));
  draw_camera(cam, run);
  cv::Mat map = img(cv::Rect(cam_w, 0, config_.width_px - cam_w, cam_h));
  draw_map(map, run);
  cv::Mat chart = img(cv::Rect(0, cam_h, 520, config_.height_px - cam_h));
  draw_chart(chart);
  cv::Mat status = img(cv::Rect(520, cam_h, config_.width_px - 520, config_.height_px - cam_h));
  draw_status(status, run);
  return img;
}

}  // namespace sp::hud
