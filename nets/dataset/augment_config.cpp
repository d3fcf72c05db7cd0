#include "nets/dataset/augment_config.h"

#include <cmath>

namespace sp::data {

std::string AugmentConfig::validate() const {
  if (zoom_stop.frames < 1) return "zoom_stop.frames must be >= 1";
  if (!(zoom_stop.max_zoom >= 1.0 && zoom_stop.max_zoom <= 4.0)) return "zoom_stop.max_zoom must be in [1, 4]";
  if (zero_cap.max_frames < 1) return "zero_cap.max_frames must be >= 1";
  if (!(zero_cap.stopped_mps > 0.0 && std::isfinite(zero_cap.stopped_mps))) return "zero_cap.stopped_mps must be > 0";
  if (!(flip.probability >= 0.0 && flip.probability <= 1.0)) return "flip.probability must be in [0, 1]";
  if (sub_crop.out_width_px < 16) return "sub_crop.out_width_px must be >= 16";
  if (!(filter.hfov_deg > 1.0 && filter.hfov_deg < 179.0)) return "filter.hfov_deg must be in (1, 179)";
  if (!(filter.vfov_deg > 1.0 && filter.vfov_deg < 179.0)) return "filter.vfov_deg must be in (1, 179)";
  if (!(filter.camera_height_m > 0.0)) return "filter.camera_height_m must be > 0";
  if (!(filter.camera_behind_bumper_m >= 0.0)) return "filter.camera_behind_bumper_m must be >= 0";
  if (!(filter.barrier_gap_m >= 0.0 && filter.triangle_gap_m >= 0.0 && filter.lead_gap_m >= 0.0))
    return "filter gaps must be >= 0";
  if (!(filter.accel_done_fraction > 0.0 && filter.accel_done_fraction <= 1.0))
    return "filter.accel_done_fraction must be in (0, 1]";
  return {};
}

}  // namespace sp::data
