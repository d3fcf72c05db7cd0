// Pictures of each augmentation for docs/augmentation.md, from a recorded dataset.
//   build/bin/augment_pictures DATASET_DIR [--out docs/img]
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <string>

#include "nets/dataset/augment_crop.h"
#include "nets/dataset/augment_filter.h"
#include "nets/dataset/augment_flip.h"
#include "nets/dataset/augment_zero_cap.h"
#include "nets/dataset/augment_zoom_stop.h"

namespace {

using namespace sp::data;

cv::Mat caption(const cv::Mat& img, const std::string& text) {
  cv::Mat out(img.rows + 18, img.cols, CV_8UC3, cv::Scalar(20, 20, 20));
  img.copyTo(out.rowRange(0, img.rows));
  cv::putText(out, text, {3, img.rows + 13}, cv::FONT_HERSHEY_SIMPLEX, 0.38, cv::Scalar(230, 230, 230), 1, cv::LINE_AA);
  return out;
}

cv::Mat hrow(const std::vector<cv::Mat>& v) {
  cv::Mat out;
  cv::hconcat(v, out);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: augment_pictures DATASET_DIR [--out docs/img]\n");
    return 2;
  }
  const std::string out = argc >= 4 ? argv[3] : "docs/img";
  const Dataset ds = Dataset::open(argv[1]);
  // 1. zoom-stop: the first sequence stopping behind an obstacle.
  for (std::size_t i = 0; i < ds.size(); ++i) {
    if (!qualifies_for_zoom_stop(ds.info(i))) continue;
    const auto z = make_zoom_stop(load_sequence(ds, i), {});
    if (!z) continue;
    const std::size_t n = z->labels.size() - 20;
    std::vector<cv::Mat> v;
    for (std::size_t k : {n - 1, n + 4, n + 9, n + 14, n + 19})
      v.push_back(caption(z->frames[k], "frame " + std::to_string(k) + " label " +
                                            std::to_string(static_cast<int>(z->labels[k].label_speed_mps * 3.6)) + " kph"));
    cv::imwrite(out + "/augment_zoom_stop.png", hrow(v));
    break;
  }
  // 2. zero-speed cap: speed trace of a long stop before / after.
  for (std::size_t i = 0; i < ds.size(); ++i) {
    const auto& l = ds.labels(i);
    const auto keep = zero_cap_keep(l, {});
    if (l.size() - keep.size() < 20) continue;
    cv::Mat plot(200, 640, CV_8UC3, cv::Scalar(255, 255, 255));
    auto trace = [&](const std::vector<std::size_t>& idx, int y0, const cv::Scalar& col, const std::string& name) {
      for (std::size_t j = 1; j < idx.size(); ++j) {
        auto pt = [&](std::size_t q) {
          return cv::Point(static_cast<int>(10 + 620.0 * q / l.size()), y0 - static_cast<int>(l[idx[q]].speed_mps * 9));
        };
        cv::line(plot, pt(j - 1), pt(j), col, 1, cv::LINE_AA);
      }
      cv::putText(plot, name + " (" + std::to_string(idx.size()) + " frames)", {12, y0 - 75}, cv::FONT_HERSHEY_SIMPLEX, 0.4, col, 1, cv::LINE_AA);
    };
    std::vector<std::size_t> all(l.size());
    for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;
    trace(all, 95, cv::Scalar(120, 120, 120), ds.info(i).name + " recorded speed");
    trace(keep, 195, cv::Scalar(200, 80, 0), "after zero-speed cap (M = 10)");
    cv::imwrite(out + "/augment_zero_cap.png", plot);
    break;
  }
  // 3. lateral sub-crop: one frame, three epochs.
  {
    const cv::Mat f = ds.frame(0, ds.labels(0).size() / 3);
    std::vector<cv::Mat> v{caption(f, "original 320x240")};
    for (int e = 0; e < 3; ++e) {
      const int o = crop_offset(1, e, 0);
      cv::Mat c = lateral_sub_crop(f, o).clone();
      v.push_back(caption(c, "epoch " + std::to_string(e) + " offset " + std::to_string(o)));
    }
    cv::Mat r(v[0].rows, 0, CV_8UC3);
    for (auto& m : v) {
      cv::Mat pad(m.rows, 6, CV_8UC3, cv::Scalar(255, 255, 255));
      cv::hconcat(std::vector<cv::Mat>{r, m, pad}, r);
    }
    cv::imwrite(out + "/augment_sub_crop.png", r);
  }
  // 4. filter: the last frame of each stop with the view-cone rule's verdict.
  {
    const FilterConfig cfg;
    std::vector<cv::Mat> v;
    for (std::size_t i = 0; i + 1 < ds.size() && v.size() < 4; ++i) {
      if (!ds.info(i).ends_with_stop || ds.info(i).kind != "drive") continue;
      const double d = camera_distance_at_rest_m(ds.info(i).stop_cause, ds.labels(i).back().stop_dist_m, cfg);
      const double need = min_visible_distance_m(ds.info(i).stop_cause, cfg);
      char t[128];
      std::snprintf(t, sizeof t, "%s at %.1f m (needs %.1f): %s", ds.info(i).stop_cause.c_str(), d, need,
                    d >= need ? "keep restart" : "drop restart");
      v.push_back(caption(ds.frame(i, ds.labels(i).size() - 1), t));
    }
    if (!v.empty()) cv::imwrite(out + "/augment_filter.png", hrow(v));
  }
  // 5. lateral label augmentation: lateral_aug frames with their corrective curvature.
  {
    std::vector<cv::Mat> v;
    for (std::size_t i = 0; i < ds.size() && v.size() < 4; ++i) {
      if (ds.info(i).kind != "lateral_aug") continue;
      const auto& l = ds.labels(i);
      const std::size_t k = l.size() / 2;
      char t[128];
      std::snprintf(t, sizeof t, "shift %+.2f m yaw %+.1f deg k %+.3f 1/m", l[k].shift_m, l[k].yaw_offset_rad * 57.2958,
                    l[k].curvature_1pm);
      v.push_back(caption(ds.frame(i, k), t));
    }
    if (!v.empty()) cv::imwrite(out + "/augment_lateral.png", hrow(v));
  }
  // 6. horizontal flip: the drive frame in the sharpest turn, as recorded and mirrored.
  {
    std::size_t best_s = 0, best_k = 0;
    double best = -1.0;
    for (std::size_t i = 0; i < ds.size(); ++i) {
      if (ds.info(i).kind != "drive") continue;
      const auto& l = ds.labels(i);
      for (std::size_t k = 0; k < l.size(); ++k)
        if (l[k].speed_mps > 2.0 && std::abs(l[k].curvature_1pm) > best) best = std::abs(l[k].curvature_1pm), best_s = i, best_k = k;
    }
    if (best >= 0.0) {
      const cv::Mat f = ds.frame(best_s, best_k);
      const FrameLabel& l = ds.labels(best_s)[best_k];
      const FrameLabel m = flip_label(l);
      char a[128], b[128];
      std::snprintf(a, sizeof a, "recorded: k %+.3f 1/m  lat %+.2f m  %.0f kph", l.curvature_1pm, l.lateral_m,
                    l.label_speed_mps * 3.6);
      std::snprintf(b, sizeof b, "flipped:  k %+.3f 1/m  lat %+.2f m  %.0f kph", m.curvature_1pm, m.lateral_m,
                    m.label_speed_mps * 3.6);
      cv::Mat pad(f.rows + 18, 6, CV_8UC3, cv::Scalar(255, 255, 255));
      cv::Mat r;
      cv::hconcat(std::vector<cv::Mat>{caption(f, a), pad, caption(flip_frame(f), b)}, r);
      cv::imwrite(out + "/augment_flip.png", r);
    }
  }
  std::printf("augmentation pictures written to %s\n", out.c_str());
  return 0;
}
