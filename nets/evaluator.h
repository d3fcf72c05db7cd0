// Offline evaluation behind `speedpilot eval`: every model streams every "drive" sequence of
// every dataset (centre crop, state reset at each sequence start) and is scored per dataset and
// per situation. Torch-free interface.
//
// Metrics (speed nets): speed MAE in kph; acceleration MAE in m/s^2 from the 1 s central
// difference (metrics.h) applied identically to label and prediction, with the frame-to-frame
// (camera rate) figure beside it. LateralNet: curvature MAE (1/m). A SpeedNet with an ego-speed
// head (net_spec.h) also has that head's MAE against the measured speed now, in kph: how well it
// tells its own speed from the video.
// Situations of a frame (a frame can be in several; "all" holds every frame):
//   approach_barrier  stop_cause == barrier, 0 <= stop_dist_m <= 40, speed >= 0.1 m/s
//   stopped           speed_mps < 0.1
//   start             standing start: in a sequence whose first frame is at rest, the frames
//                     from the first one moving (speed >= 0.1 m/s) to start_s (3 s) later
//   turn              |track curvature at s| > 0.05 1/m (label curvature when no track is given;
//                     each dataset has its own track, EvalOptions::tracks)
//   chicane           s inside a chicane's [s_m, s_m + length_m]
//
// Contract: throws DatasetError / ModelError naming the file for unreadable inputs.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace sp::nets {

struct ErrorStats {
  std::size_t frames = 0;
  double mae = 0.0;             ///< speed kph, or curvature 1/m
  double accel_mae_mps2 = 0.0;  ///< 1 s central difference (speed nets)
  double accel_f2f_mae_mps2 = 0.0;
  double ego_mae_kph = -1.0;    ///< a SpeedNet's ego-speed head against the speed now; < 0: no such head
};

struct ModelEval {
  std::string model, arch;
  bool speed = true;
  std::map<std::string, std::map<std::string, ErrorStats>> by_dataset;  ///< dataset id -> situation -> stats
  std::map<std::string, ErrorStats> overall;                            ///< situation -> stats, all datasets
};

/// The track a dataset was recorded on, for its "turn" and "chicane" situations.
struct EvalTrack {
  std::vector<std::pair<double, double>> chicane_s_m;  ///< [start, end] arc-length ranges
  std::function<double(double)> curvature_1pm;         ///< of s; empty: use the label's curvature
};

/// One model's pass over one sequence, for EvalOptions::on_sequence (views valid during the call).
struct SequenceTrace {
  std::size_t model = 0;  ///< index into the models
  const std::string& dataset;
  const std::string& sequence;
  const std::vector<double>& label;  ///< what the net learns (m/s or 1/m)
  const std::vector<double>& pred;
  const std::vector<double>& speed;  ///< measured speed now, m/s
  const std::vector<double>& ego;    ///< the ego-speed head's estimate, m/s; empty without one
};

struct EvalOptions {
  /// One per dataset (in data_dirs' order), or one for all of them; none: the label's curvature
  /// and no chicanes. Any other count is refused (std::invalid_argument).
  std::vector<EvalTrack> tracks;
  double approach_barrier_m = 40.0;
  double start_s = 3.0;                                         ///< length of the "start" situation
  int threads = 2;
  /// When set, one CSV row per scored frame and model is written here (model, dataset, sequence,
  /// frame, t_s, s_m, speed_kph, label and prediction in kph for speed nets or 1/m for LateralNet,
  /// stop_cause, stop_dist_m, barrier_state, scenario_id, situations joined by ';', and ego_kph:
  /// the ego-speed head's estimate, empty without one): where the error is, for analysis outside
  /// the tool.
  std::string frames_csv;
  /// Optional per-sequence hook (SequenceTrace, SI units).
  std::function<void(const SequenceTrace&)> on_sequence;
};

std::vector<ModelEval> evaluate(const std::vector<std::string>& models, const std::vector<std::string>& data_dirs,
                                const EvalOptions& opt, std::ostream& progress);

/// How tables and plots name evals[i]: its arch, or arch and model file when two evals share an arch.
std::string model_label(const std::vector<ModelEval>& evals, std::size_t i);

/// The paper's Table 1 over the speed models: markdown, CSV and PNG next to `stem`
/// (stem.md, stem.csv, stem.png); returns the markdown.
std::string write_table(const std::vector<ModelEval>& evals, const std::string& stem);

}  // namespace sp::nets
