// The dataset vocabulary shared by the recorder (record, import) and the trainer: one label row
// per camera frame, one info record per sequence, the dataset's metadata and its error type.
// The on-disk format is specified in docs/dataset_format.md; every field is SI.
#pragma once

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace sp::data {

inline constexpr const char* kFormatName = "speedpilot-dataset";
inline constexpr int kFormatVersion = 1;

/// Bounds every reader checks before it allocates (docs/dataset_format.md, "Limits"). They are
/// far above what `record` and `import` write (a 20-lap recording: ~300 sequences, ~2000 rows
/// per sequence, ~250 bytes per row) and far below what would exhaust memory.
struct Limits {
  static constexpr std::size_t kMaxIndexBytes = 16u << 20;     ///< dataset.json
  static constexpr std::size_t kMaxSequenceJsonBytes = 1u << 20;
  static constexpr int kMaxJsonDepth = 64;                     ///< nesting of any JSON file
  static constexpr std::size_t kMaxSequences = 100000;         ///< per dataset
  static constexpr std::size_t kMaxNameChars = 64;             ///< sequence names (directory names)
  static constexpr std::size_t kMaxTextChars = 256;            ///< id, track, style, causes
  static constexpr int kMaxFramesPerSequence = 1000000;        ///< 14 h at 20 Hz
  static constexpr std::size_t kMaxDatasetFrames = 10000000;   ///< all sequences together
  static constexpr std::size_t kMaxCsvLineChars = 4096;        ///< labels.csv, speed log
  static constexpr std::size_t kMaxCsvTextChars = 64;          ///< a text cell of labels.csv
  static constexpr int kMaxCameraPixels = 8192;                ///< width, height
  static constexpr std::size_t kMaxSpeedLogRows = 10000000;    ///< 28 h at 100 Hz
  static constexpr double kMaxSpeedMps = 150.0;                ///< |speed| of any label or log row
  static constexpr double kMaxTimeS = 1e9;                     ///< |t_s| (32 years)
};

/// One labels.csv row. stop_dist_m is +inf in memory when no stop point binds (-1 on disk).
struct FrameLabel {
  int frame = 0;                  ///< index within the sequence, 0-based
  double t_s = 0.0;               ///< session time of the frame
  double speed_mps = 0.0;         ///< measured speed
  double accel_mps2 = 0.0;        ///< measured longitudinal acceleration
  double label_speed_mps = 0.0;   ///< expert speed 0.5 s later (what SpeedNet learns)
  double target_speed_mps = 0.0;  ///< expert's planned speed
  double curvature_1pm = 0.0;     ///< expert curvature command (what LateralNet learns)
  double steer_rad = 0.0;         ///< road-wheel angle
  double s_m = 0.0;               ///< arc length on the centreline
  double lateral_m = 0.0;         ///< offset from the driven lane's centre, left positive
  double heading_err_rad = 0.0;   ///< heading minus the lane's heading
  double stop_dist_m = std::numeric_limits<double>::infinity();
  std::string stop_cause;         ///< "barrier" | "triangle" | "lead_vehicle" | ""
  std::string barrier_state;      ///< "open" | "closing" | "closed" | "opening" | "" (import)
  int lap = 0;
  std::string scenario_id;        ///< the lap's scenario draw, e.g. "B1T0L1" (see docs)
  double shift_m = 0.0;           ///< lateral_aug: camera shifted sideways, left positive
  double yaw_offset_rad = 0.0;    ///< lateral_aug: camera rotated, left positive
};

struct SequenceInfo {
  std::string name;               ///< "seq_000000"
  std::string kind = "drive";     ///< "drive" | "zoom_stop" | "lateral_aug"
  std::string stop_cause;         ///< cause of the stop that ends it, "" when none
  bool ends_with_stop = false;
  bool is_restart = false;        ///< starts from rest after a stop
  int lap = 0;
  std::uint64_t seed = 0;         ///< appearance seed of the lap
  std::string style;              ///< driver style
  std::string appearance_json = "{}";  ///< the Appearance it was rendered with, as JSON
  int frames = 0;
  bool complete = true;
};

struct CameraInfo {
  int width = 320;
  int height = 240;
  double hfov_deg = 60.0;
  double height_m = 1.3;
  double rate_hz = 20.0;
};

struct DatasetMeta {
  std::string id;
  std::string source = "sim";     ///< "sim" | "import"
  std::string track;
  std::uint64_t seed = 0;
  CameraInfo camera;
};

/// A refused dataset: which file, which line (0 when not a line-oriented file), and why.
class DatasetError : public std::runtime_error {
 public:
  DatasetError(std::string file, int line, std::string reason);
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] int line() const { return line_; }
  [[nodiscard]] const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  int line_;
  std::string reason_;
};

/// Fixed-width sequence directory name: seq_000042.
std::string sequence_name(std::size_t index);

}  // namespace sp::data
