#include "nets/dataset/augment_filter.h"

#include <cmath>

#include "common/units.h"

namespace sp::data {
namespace {

double gap_m(const std::string& cause, const FilterConfig& cfg) {
  if (cause == "barrier") return cfg.barrier_gap_m;
  if (cause == "triangle") return cfg.triangle_gap_m;
  if (cause == "lead_vehicle") return cfg.lead_gap_m;
  return 0.0;
}

}  // namespace

double min_visible_distance_m(const std::string& cause, const FilterConfig& cfg) {
  if (cause == "barrier") return cfg.barrier_post_lateral_m / std::tan(deg_to_rad(cfg.hfov_deg / 2.0));
  if (cause == "triangle") return cfg.camera_height_m / std::tan(deg_to_rad(cfg.vfov_deg / 2.0));
  return 0.0;
}

double camera_distance_at_rest_m(const std::string& cause, double stop_dist_m, const FilterConfig& cfg) {
  const double d = std::isfinite(stop_dist_m) ? std::max(0.0, stop_dist_m) : 0.0;
  return d + gap_m(cause, cfg) + cfg.camera_behind_bumper_m;
}

std::vector<bool> keep_sequences(const std::vector<SequenceInfo>& infos,
                                 const std::vector<std::vector<FrameLabel>>& labels, const FilterConfig& cfg) {
  std::vector<bool> keep(infos.size(), true);
  if (!cfg.drop_hidden_restarts) return keep;
  for (std::size_t i = 1; i < infos.size(); ++i) {
    if (!infos[i].is_restart || infos[i].kind != "drive") continue;
    // The stop it restarts from: the nearest earlier drive sequence.
    std::size_t j = i;
    while (j > 0 && infos[j - 1].kind != "drive") --j;
    if (j == 0 || labels[j - 1].empty()) continue;
    const SequenceInfo& prev = infos[j - 1];
    if (!prev.ends_with_stop) continue;
    const double d = camera_distance_at_rest_m(prev.stop_cause, labels[j - 1].back().stop_dist_m, cfg);
    keep[i] = d >= min_visible_distance_m(prev.stop_cause, cfg);
  }
  return keep;
}

std::vector<bool> keep_sequences(const Dataset& ds, const FilterConfig& cfg) {
  std::vector<SequenceInfo> infos;
  std::vector<std::vector<FrameLabel>> labels;
  for (std::size_t i = 0; i < ds.size(); ++i) {
    infos.push_back(ds.info(i));
    labels.push_back(ds.labels(i));
  }
  return keep_sequences(infos, labels, cfg);
}

std::vector<std::size_t> inferable_frames(const SequenceInfo& info, const std::vector<FrameLabel>& labels,
                                          const std::string& cause, double stop_dist_m, const FilterConfig& cfg) {
  std::vector<std::size_t> keep;
  const bool applies = cfg.drop_uninferable_frames && info.is_restart && info.kind == "drive";
  const double hidden_after_m =
      camera_distance_at_rest_m(cause, stop_dist_m, cfg) - min_visible_distance_m(cause, cfg);
  double travelled_m = 0.0;
  bool accelerating = true;
  for (std::size_t k = 0; k < labels.size(); ++k) {
    if (k > 0) travelled_m += 0.5 * (labels[k].speed_mps + labels[k - 1].speed_mps) * (labels[k].t_s - labels[k - 1].t_s);
    const FrameLabel& l = labels[k];
    if (accelerating && l.target_speed_mps > 0.0 && l.speed_mps >= cfg.accel_done_fraction * l.target_speed_mps)
      accelerating = false;
    const bool hidden = travelled_m >= hidden_after_m;
    if (!applies || !(hidden && accelerating)) keep.push_back(k);
  }
  return keep;
}

}  // namespace sp::data
