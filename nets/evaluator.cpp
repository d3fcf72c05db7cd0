#include "nets/evaluator.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "nets/dataset/dataset.h"
#include "nets/metrics.h"
#include "nets/model_io.h"
#include "nets/sequence_predict.h"

namespace sp::nets {
namespace {

struct Acc {
  MaeAccumulator mae, accel, f2f, ego;
  ErrorStats stats() const { return {mae.count(), mae.mean(), accel.mean(), f2f.mean(), ego.count() ? ego.mean() : -1.0}; }
};

// Standing start: a sequence whose first frame is at rest; its frames from the first one moving
// (speed >= 0.1 m/s) to start_s later.
std::vector<bool> start_frames(const std::vector<data::FrameLabel>& labels, double start_s) {
  std::vector<bool> out(labels.size(), false);
  if (labels.empty() || labels.front().speed_mps >= 0.1) return out;
  std::size_t k = 0;
  while (k < labels.size() && labels[k].speed_mps < 0.1) ++k;
  if (k == labels.size()) return out;
  const double t0 = labels[k].t_s;
  for (; k < labels.size() && labels[k].t_s - t0 <= start_s; ++k) out[k] = true;
  return out;
}

std::vector<std::string> situations_of(const data::FrameLabel& l, bool start, const EvalTrack& track,
                                       const EvalOptions& opt) {
  std::vector<std::string> s{"all"};
  if (start) s.emplace_back("start");
  if (l.stop_cause == "barrier" && std::isfinite(l.stop_dist_m) && l.stop_dist_m >= 0.0 &&
      l.stop_dist_m <= opt.approach_barrier_m && l.speed_mps >= 0.1)
    s.emplace_back("approach_barrier");
  if (l.speed_mps < 0.1) s.emplace_back("stopped");
  const double k = track.curvature_1pm ? track.curvature_1pm(l.s_m) : l.curvature_1pm;
  if (std::abs(k) > 0.05) s.emplace_back("turn");
  for (const auto& [a, b] : track.chicane_s_m)
    if (l.s_m >= a && l.s_m <= b) s.emplace_back("chicane");
  return s;
}

void write_row(std::ofstream& f, const std::string& model, const std::string& dataset, const std::string& seq,
               const data::FrameLabel& l, double label, double pred, const std::vector<std::string>& sits,
               const double* ego_kph) {
  char b[256];
  std::snprintf(b, sizeof b, ",%d,%.3f,%.3f,%.4f,%.5f,%.5f,", l.frame, l.t_s, l.s_m, l.speed_mps * kMpsToKph, label, pred);
  f << model << ',' << dataset << ',' << seq << b << l.stop_cause << ',';
  if (std::isfinite(l.stop_dist_m)) f << l.stop_dist_m;
  f << ',' << l.barrier_state << ',' << l.scenario_id << ',';
  for (std::size_t i = 1; i < sits.size(); ++i) f << (i > 1 ? ";" : "") << sits[i];  // sits[0] is "all"
  f << ',';
  if (ego_kph != nullptr) f << *ego_kph;
  f << '\n';
  if (!f) throw std::runtime_error("eval: cannot write the frames CSV");
}

}  // namespace

std::vector<ModelEval> evaluate(const std::vector<std::string>& models, const std::vector<std::string>& data_dirs,
                                const EvalOptions& opt, std::ostream& progress) {
  if (opt.tracks.size() > 1 && opt.tracks.size() != data_dirs.size())
    throw std::invalid_argument("eval: " + std::to_string(opt.tracks.size()) + " tracks for " +
                                std::to_string(data_dirs.size()) + " datasets (give one track, or one per dataset)");
  const EvalTrack no_track;
  const auto track_of = [&](std::size_t d) -> const EvalTrack& {
    return opt.tracks.empty() ? no_track : opt.tracks[opt.tracks.size() == 1 ? 0 : d];
  };
  torch::set_num_threads(opt.threads);
  std::vector<data::Dataset> sets;
  for (const auto& d : data_dirs) sets.push_back(data::Dataset::open(d));
  std::ofstream rows;
  if (!opt.frames_csv.empty()) {
    rows.open(opt.frames_csv);
    rows << "model,dataset,sequence,frame,t_s,s_m,speed_kph,label,pred,stop_cause,stop_dist_m,barrier_state,scenario_id,"
            "situations,ego_kph\n";
    if (!rows) throw std::runtime_error(opt.frames_csv + ": cannot write");
  }
  std::vector<ModelEval> out;
  for (std::size_t mi = 0; mi < models.size(); ++mi) {
    LoadedModel m = load_model(models[mi]);
    const bool speed = is_speed(m.card.net.arch);
    ModelEval ev{model_stem(models[mi]), to_string(m.card.net.arch), speed, {}, {}};
    std::map<std::string, std::map<std::string, Acc>> acc;
    for (std::size_t d = 0; d < sets.size(); ++d) {
      const auto& ds = sets[d];
      const double dt_s = 1.0 / ds.meta().camera.rate_hz;
      for (std::size_t s = 0; s < ds.size(); ++s) {
        if (ds.info(s).kind != "drive") continue;
        const auto& labels = ds.labels(s);
        progress << "\reval " << to_string(m.card.net.arch) << " " << ds.id() << " " << ds.info(s).name << " ("
                 << labels.size() << " frames)   " << std::flush;
        std::vector<double> ego;  // the ego-speed head's output, when the net has one
        auto pred = predict_frames(m.net, m.card, [&](std::size_t k) { return ds.frame(s, k); }, labels.size(), 32, &ego);
        std::vector<double> label;
        for (const auto& l : labels) label.push_back(speed ? l.label_speed_mps : l.curvature_1pm);
        if (opt.on_sequence) {
          std::vector<double> now;
          for (const auto& l : labels) now.push_back(l.speed_mps);
          opt.on_sequence({mi, ds.id(), ds.info(s).name, label, pred, now, ego});
        }
        std::vector<double> ap, al, fp, fl;
        if (speed) ap = central_accel(pred, dt_s), al = central_accel(label, dt_s), fp = frame_accel(pred, dt_s),
                   fl = frame_accel(label, dt_s);
        const std::vector<bool> start = start_frames(labels, opt.start_s);
        const double unit = speed ? kMpsToKph : 1.0;
        for (std::size_t k = 0; k < labels.size(); ++k) {
          const auto sits = situations_of(labels[k], start[k], track_of(d), opt);
          for (const auto& sit : sits)
            for (Acc* a : {&acc[ds.id()][sit], &acc["*"][sit]}) {
              a->mae.add(pred[k] * unit, label[k] * unit);
              if (speed) a->accel.add(ap[k], al[k]), a->f2f.add(fp[k], fl[k]);
              if (!ego.empty()) a->ego.add(ego[k] * kMpsToKph, labels[k].speed_mps * kMpsToKph);
            }
          if (rows.is_open()) {
            const double ego_kph = ego.empty() ? 0.0 : ego[k] * kMpsToKph;
            write_row(rows, ev.model, ds.id(), ds.info(s).name, labels[k], label[k] * unit, pred[k] * unit, sits,
                      ego.empty() ? nullptr : &ego_kph);
          }
        }
      }
    }
    for (auto& [id, sits] : acc)
      for (auto& [sit, a] : sits) (id == "*" ? ev.overall[sit] : ev.by_dataset[id][sit]) = a.stats();
    out.push_back(std::move(ev));
  }
  progress << "\n";
  return out;
}

std::string model_label(const std::vector<ModelEval>& evals, std::size_t i) {
  namespace fs = std::filesystem;
  const ModelEval& e = evals.at(i);
  const fs::path p(e.model);
  bool same_arch = false, same_file = false;
  for (std::size_t k = 0; k < evals.size(); ++k) {
    if (k == i || evals[k].arch != e.arch) continue;
    same_arch = true;
    same_file = same_file || fs::path(evals[k].model).filename() == p.filename();
  }
  if (!same_arch) return e.arch;
  // round0/speednet and round1/speednet: the folder tells them apart.
  return e.arch + " " + (same_file ? (p.parent_path().filename() / p.filename()).string() : p.filename().string());
}

std::string write_table(const std::vector<ModelEval>& evals, const std::string& stem) {
  const std::vector<std::string> sits{"all", "approach_barrier", "stopped", "start", "turn", "chicane"};
  std::string md = "| model | situation | frames | speed MAE [kph] | accel MAE 1 s [m/s²] | accel MAE frame-to-frame [m/s²] |\n"
                   "|---|---|---:|---:|---:|---:|\n";
  std::string csv = "model,arch,situation,frames,speed_mae_kph,accel_mae_mps2,accel_f2f_mae_mps2\n";
  std::vector<std::vector<std::string>> rows;
  char buf[512];
  bool long_labels = false;
  for (std::size_t i = 0; i < evals.size(); ++i) {
    const ModelEval& e = evals[i];
    if (!e.speed) continue;
    const std::string label = model_label(evals, i);
    long_labels = long_labels || label.size() > 10;
    for (const auto& sit : sits) {
      auto it = e.overall.find(sit);
      if (it == e.overall.end()) continue;
      const ErrorStats& s = it->second;
      std::snprintf(buf, sizeof buf, "| %s | %s | %zu | %.2f | %.3f | %.3f |\n", label.c_str(), sit.c_str(), s.frames,
                    s.mae, s.accel_mae_mps2, s.accel_f2f_mae_mps2);
      md += buf;
      std::snprintf(buf, sizeof buf, "%s,%s,%s,%zu,%.4f,%.5f,%.5f\n", e.model.c_str(), e.arch.c_str(), sit.c_str(),
                    s.frames, s.mae, s.accel_mae_mps2, s.accel_f2f_mae_mps2);
      csv += buf;
      char a[32], b[32], c[32];
      std::snprintf(a, sizeof a, "%.2f", s.mae);
      std::snprintf(b, sizeof b, "%.3f", s.accel_mae_mps2);
      std::snprintf(c, sizeof c, "%.3f", s.accel_f2f_mae_mps2);
      rows.push_back({label, sit, std::to_string(s.frames), a, b, c});
    }
  }
  auto write = [](const std::string& path, const std::string& text) {
    std::ofstream f(path);
    if (!(f << text)) throw std::runtime_error(path + ": cannot write");
  };
  write(stem + ".md", md);
  write(stem + ".csv", csv);
  // PNG: the table drawn as text (OpenCV Hershey, ASCII).
  const std::vector<std::string> head{"model", "situation", "frames", "speed MAE kph", "accel MAE 1s m/s^2", "accel f2f m/s^2"};
  const int off = long_labels ? 200 : 0;  // room for "arch file" names
  const std::vector<int> col_x{12, 110 + off, 290 + off, 380 + off, 530 + off, 720 + off};
  const int row_h = 26, w = 900 + off, h = row_h * static_cast<int>(rows.size() + 2) + 10;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  auto put = [&](const std::string& t, int col, int row, bool bold) {
    cv::putText(img, t, {col_x[static_cast<std::size_t>(col)], row_h * (row + 1)}, cv::FONT_HERSHEY_SIMPLEX, 0.5,
                cv::Scalar(0, 0, 0), bold ? 2 : 1, cv::LINE_AA);
  };
  for (std::size_t c = 0; c < head.size(); ++c) put(head[c], static_cast<int>(c), 0, true);
  cv::line(img, {0, row_h + 8}, {w, row_h + 8}, cv::Scalar(0, 0, 0), 1);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (r > 0 && rows[r][0] != rows[r - 1][0])
      cv::line(img, {0, row_h * static_cast<int>(r + 1) + 8}, {w, row_h * static_cast<int>(r + 1) + 8},
               cv::Scalar(180, 180, 180), 1);
    for (std::size_t c = 0; c < rows[r].size(); ++c) put(rows[r][c], static_cast<int>(c), static_cast<int>(r + 1), false);
  }
  if (!cv::imwrite(stem + ".png", img)) throw std::runtime_error(stem + ".png: cannot write");
  return md;
}

}  // namespace sp::nets
