// `speedpilot record`: the expert drives randomized laps (SimSession + ExpertDriver), the
// forward camera renders every 5th physics step (20 Hz at 100 Hz), and frames with their labels
// go to a DatasetWriter. Each lap gets its own appearance seed mix_seed(seed, lap) and the next
// driver style of `styles`. label_speed_mps is the measured speed 0.5 s later (a look-ahead
// queue, not a guess), held at the end of the recording.
//
// Lateral augmentation (kind "lateral_aug"): `lateral_aug_per_s` times a second the camera also
// renders from the pose shifted by +-[0.5, 1] m and rotated by +-[3, 6] deg, labelled with the
// pure-pursuit curvature that brings the car back to the lane from there (the expert's own
// look-ahead law, lateral_correction_curvature()).
//
// Many tracks: track_files() turns the --track arguments (files, folders of *.yaml / *.yml
// tracks, or list files *.txt / *.list with one track path per line, relative to the list)
// into the ordered list of track files; record over N > 1 tracks writes one dataset per track
// into OUT/<index>_<track name>/ with seed + index (track_dataset_dir(), track_seed()).
// Styles: one per dataset by default (`styles` holds one name); several only when asked for.
//
// On-policy relabelling (DAgger), policy "net": the networks drive instead of the expert
// (rt::SimRun with the net policy under the supervisor and the safety driver, each lap its own
// episode from lap k's standing start, like endurance) while the expert shadows the run — fed
// the ground truth every physics step, its commands never executed — and labels every frame the
// networks saw with what it would command in that state: curvature_1pm its pure-pursuit
// curvature, target_speed_mps its wanted speed, label_speed_mps the speed its rollout from the
// state reaches label_horizon_s later (sim::expert_speed_after; on the expert's own states that
// is the measured future speed of the off-policy label, within 0.03 kph). No lateral_aug frames:
// the visited states are the off-lane ones.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "common/vehicle_state.h"
#include "nets/dataset/types.h"
#include "track_sim/sim_session.h"
#include "track_sim/track.h"

namespace sp::rec {

struct RecordProgress {
  int lap = 0;          ///< laps finished
  int laps = 0;         ///< laps wanted
  std::size_t frames = 0;
  double sim_time_s = 0.0;
};

struct RecordOptions {
  int laps = 20;
  std::uint64_t seed = 1;
  std::vector<std::string> styles{"calm", "normal", "sporty"};
  bool randomize_appearance = true;
  bool lateral_aug = true;
  double lateral_aug_per_s = 2.0;
  double camera_rate_hz = 20.0;
  double label_horizon_s = 0.5;
  std::string track_file;   ///< for the dataset id and metadata
  std::string policy = "expert";  ///< who drives: "expert" or "net" (on-policy, above)
  std::string models_dir = "assets/models";  ///< policy net: the networks (rt::SimRunOptions)
  std::string speed_model = "speednet";
  std::string lateral_model = "lateralnet";
  /// Called for every drive frame with the state it was taken in and its label
  /// (label_speed_mps is final for policy net only; the expert's is known horizon frames later).
  std::function<void(const sim::GroundTruth&, const data::FrameLabel&)> on_frame;
  std::function<void(const RecordProgress&)> on_progress;
  /// Polled every physics step: true ends the recording there, as if the last lap had ended
  /// (pending frames labelled and written, the open sequence closed; the dataset stays valid).
  std::function<bool()> should_stop;

  [[nodiscard]] std::string validate() const;
};

struct RecordSummary {
  int laps = 0;
  int laps_valid = 0;
  std::size_t sequences = 0;
  std::size_t frames = 0;
  std::size_t lateral_frames = 0;
  std::map<std::string, int> stops_by_cause;
  double sim_time_s = 0.0;
  std::size_t engaged_frames = 0;  ///< policy net: drive frames in which the system drove
  std::string id;
  bool interrupted = false;  ///< should_stop ended it before the last lap
};

/// Records into out_dir (which must not hold a dataset yet).
RecordSummary record_dataset(const sim::Track& track, const std::string& out_dir, const RecordOptions& options);

/// Pure pursuit from `pose` to the driven lane at the expert's look-ahead (2.5 + 0.35 v, 3..8 m).
double lateral_correction_curvature(const sim::Track& track, const Pose2& pose, double s_m, double speed_mps);

/// The track files named by `args`, in order (a folder's tracks in name order). Throws
/// std::invalid_argument naming the argument that is missing, an empty folder or list, or more
/// than max_tracks tracks.
std::vector<std::string> track_files(const std::vector<std::string>& args, std::size_t max_tracks = 1000);
/// OUT/<index as 3 digits>_<track name> (the name with anything but [A-Za-z0-9_-] as '_').
std::string track_dataset_dir(const std::string& out_root, std::size_t index, const std::string& track_name);
/// The scenario/appearance seed of the index-th track: seed + index.
[[nodiscard]] inline std::uint64_t track_seed(std::uint64_t seed, std::size_t index) { return seed + index; }

/// "sim-<track>-seed<S>-laps<N>-<8 hex of the options>".
std::string dataset_id(const std::string& track_name, const RecordOptions& options);

}  // namespace sp::rec
