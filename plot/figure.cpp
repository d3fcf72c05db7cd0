#include "plot/figure.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "plot/axis_ticks.h"

namespace sp::plot {
namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kTextScale = 0.45;
constexpr double kTitleScale = 0.6;
constexpr int kFigureTitleBand_px = 34;
constexpr int kXIntervals = 8, kYIntervals = 6;  // about this many tick intervals per axis
// Margins around each panel's plot area: room for title, tick labels and axis labels.
constexpr int kLeft_px = 72, kRight_px = 16, kTop_px = 30, kBottom_px = 48;
const cv::Scalar kInk(40, 40, 40), kGrid(225, 225, 225), kWhite(255, 255, 255);

std::pair<double, double> data_range(const std::vector<Series>& series, bool use_x) {
  double lo = INFINITY, hi = -INFINITY;
  for (const Series& s : series)
    for (std::size_t i = 0; i < s.x.size(); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        const double v = use_x ? s.x[i] : s.y[i];
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
  if (lo > hi) return {0.0, 1.0};
  return {lo, hi};
}

/// Hershey fonts are ASCII-only: spell the few symbols plots use, drop any other non-ASCII.
std::string ascii_label(const std::string& text) {
  static const std::pair<const char*, const char*> kMap[] = {
      {"±", "+/-"}, {"→", "->"}, {"²", "^2"}, {"³", "^3"}, {"°", " deg"}, {"…", "..."}};
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    bool mapped = false;
    for (const auto& [from, to] : kMap) {
      const std::size_t n = std::char_traits<char>::length(from);
      if (text.compare(i, n, from) == 0) {
        out += to;
        i += n;
        mapped = true;
        break;
      }
    }
    if (mapped) continue;
    const auto c = static_cast<unsigned char>(text[i++]);
    if (c < 0x80)
      out += static_cast<char>(c);
    else
      while (i < text.size() && (static_cast<unsigned char>(text[i]) & 0xC0) == 0x80) ++i;
  }
  return out;
}

void put_text(cv::Mat& img, const std::string& raw, cv::Point anchor, double scale, double align_x,
              double align_y, int thickness = 1) {
  const std::string text = ascii_label(raw);
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, scale, thickness, &baseline);
  const cv::Point org(anchor.x - static_cast<int>(align_x * size.width),
                      anchor.y + static_cast<int>((1.0 - align_y) * size.height));
  cv::putText(img, text, org, kFont, scale, kInk, thickness, cv::LINE_AA);
}

void put_vertical_text(cv::Mat& img, const std::string& raw, cv::Point center) {
  const std::string text = ascii_label(raw);
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, kTextScale, 1, &baseline);
  cv::Mat strip(size.height + baseline + 4, size.width + 4, CV_8UC3, kWhite);
  cv::putText(strip, text, {2, size.height + 2}, kFont, kTextScale, kInk, 1, cv::LINE_AA);
  cv::Mat rotated;
  cv::rotate(strip, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
  cv::Rect dst(center.x - rotated.cols / 2, center.y - rotated.rows / 2, rotated.cols,
               rotated.rows);
  dst &= cv::Rect(0, 0, img.cols, img.rows);
  if (dst.area() > 0) rotated(cv::Rect(0, 0, dst.width, dst.height)).copyTo(img(dst));
}

/// Polyline with gaps at non-finite samples; dashes follow the path length.
void draw_series(cv::Mat& img, const std::vector<cv::Point2d>& pts, const std::vector<bool>& valid,
                 const Series& s) {
  constexpr double kDash_px = 10.0, kGap_px = 6.0;
  double phase = 0.0;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    if (!valid[i - 1] || !valid[i]) continue;
    const cv::Point2d a = pts[i - 1], b = pts[i];
    if (s.style == LineStyle::kSolid) {
      cv::line(img, a, b, s.color.bgr(), s.thickness_px, cv::LINE_AA);
      continue;
    }
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    double pos = 0.0;
    while (pos < len) {
      const double period_pos = std::fmod(phase, kDash_px + kGap_px);
      const bool on = period_pos < kDash_px;
      const double run =
          std::min(len - pos, on ? kDash_px - period_pos : kDash_px + kGap_px - period_pos);
      if (on) {
        const cv::Point2d p0 = a + (b - a) * (pos / len), p1 = a + (b - a) * ((pos + run) / len);
        cv::line(img, p0, p1, s.color.bgr(), s.thickness_px, cv::LINE_AA);
      }
      pos += run;
      phase += run;
    }
  }
}

}  // namespace

Color palette(std::size_t index) {
  static constexpr Color kCycle[] = {kBlue,   kOrange,       kGreen,          kRed,
                                     kPurple, {140, 86, 75}, {227, 119, 194}, {188, 189, 34}};
  return kCycle[index % (sizeof kCycle / sizeof kCycle[0])];
}

// ---- Panel ------------------------------------------------------------------------------
Panel& Panel::title(std::string text) {
  title_ = std::move(text);
  return *this;
}
Panel& Panel::xlabel(std::string text) {
  xlabel_ = std::move(text);
  return *this;
}
Panel& Panel::ylabel(std::string text) {
  ylabel_ = std::move(text);
  return *this;
}
Panel& Panel::xlim(double lo, double hi) {
  xlim_ = {lo, hi};
  return *this;
}
Panel& Panel::ylim(double lo, double hi) {
  ylim_ = {lo, hi};
  return *this;
}
Panel& Panel::legend(bool show) {
  legend_ = show;
  return *this;
}

Panel& Panel::line(std::vector<double> xs, std::vector<double> ys, std::string label,
                   std::optional<Color> color, LineStyle style, int thickness_px) {
  if (xs.size() != ys.size())
    throw std::invalid_argument("Panel::line: xs and ys differ in length");
  const Color c = color.value_or(palette(series_.size()));
  series_.push_back(
      {std::move(xs), std::move(ys), std::move(label), c, style, std::max(1, thickness_px)});
  return *this;
}

std::pair<double, double> Panel::x_range() const {
  if (xlim_) return *xlim_;
  const auto [lo, hi] = data_range(series_, true);
  const AxisTicks t = nice_ticks(lo, hi, kXIntervals);
  return {t.lo, t.hi};
}

std::pair<double, double> Panel::y_range() const {
  if (ylim_) return *ylim_;
  const auto [lo, hi] = data_range(series_, false);
  const double pad = 0.05 * (hi - lo);
  const AxisTicks t = nice_ticks(lo - pad, hi + pad, kYIntervals);
  return {t.lo, t.hi};
}

// ---- Figure -----------------------------------------------------------------------------
Figure::Figure(int rows, int cols, int width_px, int height_px)
    : rows_(rows), cols_(cols), width_px_(width_px), height_px_(height_px) {
  if (rows <= 0 || cols <= 0 || width_px <= 0 || height_px <= 0)
    throw std::invalid_argument("Figure: rows, cols, width_px and height_px must be > 0");
  panels_.resize(static_cast<std::size_t>(rows * cols));
}

Panel& Figure::panel(int row, int col) {
  return const_cast<Panel&>(at(row, col));
}

const Panel& Figure::at(int row, int col) const {
  if (row < 0 || row >= rows_ || col < 0 || col >= cols_)
    throw std::out_of_range("Figure::panel: (" + std::to_string(row) + ", " + std::to_string(col) +
                            ") outside the grid");
  return panels_[static_cast<std::size_t>(row * cols_ + col)];
}

Figure& Figure::title(std::string text) {
  title_ = std::move(text);
  return *this;
}

cv::Rect Figure::plot_area(int row, int col) const {
  (void)at(row, col);  // bounds check
  const int top_band = title_.empty() ? 0 : kFigureTitleBand_px;
  const double cell_w = static_cast<double>(width_px_) / cols_;
  const double cell_h = static_cast<double>(height_px_ - top_band) / rows_;
  const int x0 = static_cast<int>(col * cell_w), y0 = top_band + static_cast<int>(row * cell_h);
  const int w = static_cast<int>(cell_w) - kLeft_px - kRight_px;
  const int h = static_cast<int>(cell_h) - kTop_px - kBottom_px;
  return {x0 + kLeft_px, y0 + kTop_px, std::max(w, 1), std::max(h, 1)};
}

cv::Point2d Figure::data_to_pixel(int row, int col, double x, double y) const {
  const Panel& p = at(row, col);
  const cv::Rect area = plot_area(row, col);
  const auto [x0, x1] = p.x_range();
  const auto [y0, y1] = p.y_range();
  const double u = (x - x0) / (x1 - x0), v = (y - y0) / (y1 - y0);
  return {area.x + u * (area.width - 1), area.y + (1.0 - v) * (area.height - 1)};
}

void Figure::draw_panel(cv::Mat& img, int row, int col) const {
  const Panel& p = at(row, col);
  const cv::Rect area = plot_area(row, col);
  const auto [x0, x1] = p.x_range();
  const auto [y0, y1] = p.y_range();
  const AxisTicks xt = nice_ticks(x0, x1, kXIntervals), yt = nice_ticks(y0, y1, kYIntervals);

  // Grid and ticks (only those inside explicit limits).
  for (double xv : xt.values) {
    if (xv < std::min(x0, x1) - 1e-9 || xv > std::max(x0, x1) + 1e-9) continue;
    const int px = static_cast<int>(std::lround(data_to_pixel(row, col, xv, y0).x));
    cv::line(img, {px, area.y}, {px, area.y + area.height - 1}, kGrid, 1);
    cv::line(img, {px, area.y + area.height}, {px, area.y + area.height + 4}, kInk, 1);
    put_text(img, format_tick(xv, xt.step), {px, area.y + area.height + 8}, kTextScale, 0.5, 0.0);
  }
  for (double yv : yt.values) {
    if (yv < std::min(y0, y1) - 1e-9 || yv > std::max(y0, y1) + 1e-9) continue;
    const int py = static_cast<int>(std::lround(data_to_pixel(row, col, x0, yv).y));
    cv::line(img, {area.x, py}, {area.x + area.width - 1, py}, kGrid, 1);
    cv::line(img, {area.x - 5, py}, {area.x - 1, py}, kInk, 1);
    put_text(img, format_tick(yv, yt.step), {area.x - 8, py}, kTextScale, 1.0, 0.5);
  }

  // Data, clipped to the plot area by drawing into its ROI.
  cv::Mat roi = img(area);
  for (const Series& s : p.series_) {
    std::vector<cv::Point2d> pts(s.x.size());
    std::vector<bool> valid(s.x.size());
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      valid[i] = std::isfinite(s.x[i]) && std::isfinite(s.y[i]);
      if (valid[i]) pts[i] = data_to_pixel(row, col, s.x[i], s.y[i]) - cv::Point2d(area.tl());
    }
    draw_series(roi, pts, valid, s);
  }
  cv::rectangle(img, area, kInk, 1);

  // Labels.
  const int cx = area.x + area.width / 2;
  if (!p.title_.empty()) put_text(img, p.title_, {cx, area.y - 8}, kTitleScale, 0.5, 1.0, 1);
  if (!p.xlabel_.empty())
    put_text(img, p.xlabel_, {cx, area.y + area.height + 28}, kTextScale, 0.5, 0.0);
  if (!p.ylabel_.empty())
    put_vertical_text(img, p.ylabel_, {area.x - 56, area.y + area.height / 2});

  // Legend, top right inside the plot area.
  std::vector<const Series*> listed;
  for (const Series& s : p.series_)
    if (!s.label.empty()) listed.push_back(&s);
  if (!p.legend_ || listed.empty()) return;
  int text_w = 0, baseline = 0;
  const int row_h = 18;
  for (const Series* s : listed)
    text_w = std::max(
        text_w, cv::getTextSize(ascii_label(s->label), kFont, kTextScale, 1, &baseline).width);
  const cv::Rect box(area.x + area.width - text_w - 52, area.y + 6, text_w + 44,
                     row_h * static_cast<int>(listed.size()) + 8);
  cv::rectangle(img, box, kWhite, cv::FILLED);
  cv::rectangle(img, box, kGrid, 1);
  for (std::size_t i = 0; i < listed.size(); ++i) {
    const int y = box.y + 4 + row_h * static_cast<int>(i) + row_h / 2;
    Series sample = *listed[i];
    draw_series(img, {{box.x + 6.0, double(y)}, {box.x + 32.0, double(y)}}, {true, true}, sample);
    put_text(img, sample.label, {box.x + 38, y}, kTextScale, 0.0, 0.5);
  }
}

cv::Mat Figure::render() const {
  cv::Mat img(height_px_, width_px_, CV_8UC3, kWhite);
  if (!title_.empty())
    put_text(img, title_, {width_px_ / 2, kFigureTitleBand_px / 2}, 0.7, 0.5, 0.5, 2);
  for (int r = 0; r < rows_; ++r)
    for (int c = 0; c < cols_; ++c) draw_panel(img, r, c);
  return img;
}

void Figure::save(const std::string& path) const {
  bool ok = false;
  try {
    ok = cv::imwrite(path, render());
  } catch (const cv::Exception& ex) {
    throw std::runtime_error("Figure::save: cannot write '" + path + "': " + ex.what());
  }
  if (!ok) throw std::runtime_error("Figure::save: cannot write '" + path + "'");
}

}  // namespace sp::plot
