// Small PNG plotting library on OpenCV: multi-panel figures of line plots with axes, ticks,
// labels, title and legend. Used for step responses, training curves and endurance plots.
//
//   sp::plot::Figure fig(/*rows=*/2, /*cols=*/1, /*width_px=*/1200, /*height_px=*/800);
//   fig.title("Speed steps");
//   fig.panel(0, 0).title("speed").xlabel("t [s]").ylabel("v [kph]")
//       .line(t, v_target, "target", sp::plot::kGray, sp::plot::LineStyle::kDashed)
//       .line(t, v_fuzzy, "fuzzy");
//   fig.save("docs/img/steps.png");
//
// Contract:
//  - Axis ranges come from the data (padded to nice ticks) unless xlim()/ylim() set them.
//  - Non-finite samples break a line (a gap), they are never drawn as zero.
//  - A series without an explicit colour takes the next palette colour of its panel.
//  - Text is drawn with OpenCV's ASCII Hershey fonts: ±, →, ², ³, °, … are spelled out
//    (+/-, ->, ^2, ^3, deg, ...), other non-ASCII characters are dropped.
//  - data_to_pixel() gives the exact pixel mapping render() uses, for tests and annotations.
//  - save() throws std::runtime_error naming the path if the image cannot be written;
//    panel() throws std::out_of_range outside the grid; the constructor throws
//    std::invalid_argument for a non-positive grid or size.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sp::plot {

struct Color {
  std::uint8_t r = 0, g = 0, b = 0;
  [[nodiscard]] cv::Scalar bgr() const { return {double(b), double(g), double(r)}; }
};

inline constexpr Color kBlack{0, 0, 0};
inline constexpr Color kGray{128, 128, 128};
inline constexpr Color kBlue{31, 119, 180};
inline constexpr Color kOrange{255, 127, 14};
inline constexpr Color kGreen{44, 160, 44};
inline constexpr Color kRed{214, 39, 40};
inline constexpr Color kPurple{148, 103, 189};

/// The automatic colour cycle (matplotlib's "tab10" start).
Color palette(std::size_t index);

enum class LineStyle { kSolid, kDashed };

struct Series {
  std::vector<double> x;
  std::vector<double> y;
  std::string label;  ///< empty: not listed in the legend
  Color color;
  LineStyle style = LineStyle::kSolid;
  int thickness_px = 2;
};

class Panel {
 public:
  Panel& title(std::string text);
  Panel& xlabel(std::string text);
  Panel& ylabel(std::string text);
  Panel& xlim(double lo, double hi);
  Panel& ylim(double lo, double hi);
  Panel& legend(bool show);
  /// xs and ys must have equal length (std::invalid_argument otherwise).
  Panel& line(std::vector<double> xs, std::vector<double> ys, std::string label = "",
              std::optional<Color> color = std::nullopt, LineStyle style = LineStyle::kSolid,
              int thickness_px = 2);

  [[nodiscard]] const std::vector<Series>& series() const { return series_; }
  /// Axis ranges as drawn: explicit limits, else the data range rounded out to nice ticks.
  [[nodiscard]] std::pair<double, double> x_range() const;
  [[nodiscard]] std::pair<double, double> y_range() const;

 private:
  friend class Figure;
  std::string title_, xlabel_, ylabel_;
  std::optional<std::pair<double, double>> xlim_, ylim_;
  bool legend_ = true;
  std::vector<Series> series_;
};

class Figure {
 public:
  Figure(int rows, int cols, int width_px, int height_px);

  Panel& panel(int row, int col);
  Figure& title(std::string text);

  [[nodiscard]] cv::Mat render() const;  ///< CV_8UC3, width_px x height_px, white background
  void save(const std::string& path) const;

  /// Plot-area rectangle of a panel, in figure pixels.
  [[nodiscard]] cv::Rect plot_area(int row, int col) const;
  /// Figure pixel (sub-pixel precision) at which panel (row, col) draws data point (x, y).
  [[nodiscard]] cv::Point2d data_to_pixel(int row, int col, double x, double y) const;

  [[nodiscard]] int width_px() const { return width_px_; }
  [[nodiscard]] int height_px() const { return height_px_; }

 private:
  void draw_panel(cv::Mat& img, int row, int col) const;
  [[nodiscard]] const Panel& at(int row, int col) const;

  int rows_, cols_, width_px_, height_px_;
  std::string title_;
  std::vector<Panel> panels_;
};

}  // namespace sp::plot
