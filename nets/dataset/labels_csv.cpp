#include "nets/dataset/labels_csv.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <ostream>

#include "nets/dataset/bounded_read.h"

namespace sp::data {
namespace {

constexpr int kColumns = 18;

bool valid_token(const std::string& s) {
  for (char c : s)
    if (c == ',' || c == '\n' || c == '\r' || c == '"') return false;
  return true;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur.push_back(c);
    }
  }
  out.push_back(cur);
  return out;
}

class RowParser {
 public:
  RowParser(const std::string& file, int line, const std::vector<std::string>& cells)
      : file_(file), line_(line), cells_(cells) {}

  double number(int col, const char* name) {
    const std::string& s = cells_[static_cast<std::size_t>(col)];
    double v = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v))
      throw DatasetError(file_, line_, std::string("column ") + name + ": '" + clip(s) + "' is not a finite number");
    return v;
  }
  int integer(int col, const char* name) {
    const std::string& s = cells_[static_cast<std::size_t>(col)];
    int v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size())
      throw DatasetError(file_, line_, std::string("column ") + name + ": '" + clip(s) + "' is not an integer");
    return v;
  }
  const std::string& text(int col, const char* name) const {
    const std::string& s = cells_[static_cast<std::size_t>(col)];
    if (s.size() > Limits::kMaxCsvTextChars)
      throw DatasetError(file_, line_, std::string("column ") + name + ": '" + clip(s) + "' is longer than " +
                                           std::to_string(Limits::kMaxCsvTextChars) + " characters");
    return s;
  }

 private:
  const std::string& file_;
  int line_;
  const std::vector<std::string>& cells_;
};

}  // namespace

const std::string& labels_csv_header() {
  static const std::string h =
      "frame,t_s,speed_mps,accel_mps2,label_speed_mps,target_speed_mps,curvature_1pm,steer_rad,s_m,"
      "lateral_m,heading_err_rad,stop_dist_m,stop_cause,barrier_state,lap,scenario_id,shift_m,"
      "yaw_offset_rad";
  return h;
}

void write_label_row(std::ostream& out, const FrameLabel& l) {
  if (!valid_token(l.stop_cause) || !valid_token(l.barrier_state) || !valid_token(l.scenario_id))
    throw std::invalid_argument("labels.csv: text fields must not contain ',', '\"' or newlines");
  out << std::setprecision(9) << l.frame << ',' << l.t_s << ',' << l.speed_mps << ',' << l.accel_mps2 << ','
      << l.label_speed_mps << ',' << l.target_speed_mps << ',' << l.curvature_1pm << ',' << l.steer_rad << ','
      << l.s_m << ',' << l.lateral_m << ',' << l.heading_err_rad << ','
      << (std::isfinite(l.stop_dist_m) ? l.stop_dist_m : -1.0) << ',' << l.stop_cause << ','
      << l.barrier_state << ',' << l.lap << ',' << l.scenario_id << ',' << l.shift_m << ','
      << l.yaw_offset_rad << '\n';
}

std::vector<FrameLabel> read_labels_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DatasetError(path, 0, "cannot open");
  std::string line;
  auto next = [&](int line_no) {
    const LineRead r = getline_bounded(in, line, Limits::kMaxCsvLineChars);
    if (r == LineRead::kTooLong)
      throw DatasetError(path, line_no, "line longer than " + std::to_string(Limits::kMaxCsvLineChars) +
                                            " characters (refused)");
    return r == LineRead::kOk;
  };
  if (!next(1)) throw DatasetError(path, 1, "empty file (no header)");
  if (line != labels_csv_header())
    throw DatasetError(path, 1, "unexpected header '" + clip(line) + "' (expected '" + labels_csv_header() + "')");
  std::vector<FrameLabel> rows;
  int line_no = 1;
  while (next(line_no + 1)) {
    ++line_no;
    if (line.empty()) continue;
    if (rows.size() >= static_cast<std::size_t>(Limits::kMaxFramesPerSequence))
      throw DatasetError(path, line_no, "more than " + std::to_string(Limits::kMaxFramesPerSequence) +
                                            " rows (refused)");
    const std::vector<std::string> cells = split(line);
    if (static_cast<int>(cells.size()) != kColumns)
      throw DatasetError(path, line_no, "expected " + std::to_string(kColumns) + " columns, found " +
                                            std::to_string(cells.size()));
    RowParser p(path, line_no, cells);
    FrameLabel l;
    l.frame = p.integer(0, "frame");
    l.t_s = p.number(1, "t_s");
    l.speed_mps = p.number(2, "speed_mps");
    l.accel_mps2 = p.number(3, "accel_mps2");
    l.label_speed_mps = p.number(4, "label_speed_mps");
    l.target_speed_mps = p.number(5, "target_speed_mps");
    l.curvature_1pm = p.number(6, "curvature_1pm");
    l.steer_rad = p.number(7, "steer_rad");
    l.s_m = p.number(8, "s_m");
    l.lateral_m = p.number(9, "lateral_m");
    l.heading_err_rad = p.number(10, "heading_err_rad");
    const double d = p.number(11, "stop_dist_m");
    l.stop_dist_m = d < 0.0 ? std::numeric_limits<double>::infinity() : d;
    l.stop_cause = p.text(12, "stop_cause");
    l.barrier_state = p.text(13, "barrier_state");
    l.lap = p.integer(14, "lap");
    l.scenario_id = p.text(15, "scenario_id");
    l.shift_m = p.number(16, "shift_m");
    l.yaw_offset_rad = p.number(17, "yaw_offset_rad");
    if (l.frame != static_cast<int>(rows.size()))
      throw DatasetError(path, line_no, "frame " + std::to_string(l.frame) + " out of order (expected " +
                                            std::to_string(rows.size()) + ")");
    if (l.speed_mps < 0.0 || l.label_speed_mps < 0.0)
      throw DatasetError(path, line_no, "negative speed");
    if (l.speed_mps > Limits::kMaxSpeedMps || l.label_speed_mps > Limits::kMaxSpeedMps ||
        std::abs(l.target_speed_mps) > Limits::kMaxSpeedMps)
      throw DatasetError(path, line_no, "speed above " + std::to_string(static_cast<int>(Limits::kMaxSpeedMps)) +
                                            " m/s (refused)");
    if (std::abs(l.t_s) > Limits::kMaxTimeS) throw DatasetError(path, line_no, "column t_s: beyond 1e9 s (refused)");
    rows.push_back(l);
  }
  return rows;
}

}  // namespace sp::data
