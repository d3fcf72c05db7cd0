#include "plot/figure.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>

namespace sp::plot {
namespace {

bool is_color(const cv::Mat& img, cv::Point2d p, Color c, int tol = 40) {
  const cv::Vec3b px =
      img.at<cv::Vec3b>(static_cast<int>(std::lround(p.y)), static_cast<int>(std::lround(p.x)));
  return std::abs(px[2] - c.r) <= tol && std::abs(px[1] - c.g) <= tol &&
         std::abs(px[0] - c.b) <= tol;
}

const Color kWhiteC{255, 255, 255};

TEST(Figure, SavesAPngOfTheRequestedSize) {
  Figure fig(2, 3, 900, 500);
  fig.title("grid").panel(1, 2).title("p").line({0, 1, 2}, {0, 1, 4}, "y");
  const auto path = std::filesystem::temp_directory_path() / "sp_report_figure_test.png";
  fig.save(path.string());
  const cv::Mat img = cv::imread(path.string());
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 900);
  EXPECT_EQ(img.rows, 500);
  std::filesystem::remove(path);
}

TEST(Figure, DataLinesAreDrawnWhereTheAxesMapThem) {
  Figure fig(1, 1, 600, 400);
  fig.panel(0, 0)
      .xlim(0, 10)
      .ylim(0, 1)
      .legend(false)
      .line({0, 10}, {0.5, 0.5}, "", kRed, LineStyle::kSolid, 3)
      .line({2, 2}, {0, 1}, "", kBlue, LineStyle::kSolid, 3);
  const cv::Mat img = fig.render();
  EXPECT_TRUE(is_color(img, fig.data_to_pixel(0, 0, 7.0, 0.5), kRed));     // horizontal line
  EXPECT_TRUE(is_color(img, fig.data_to_pixel(0, 0, 2.0, 0.8), kBlue));    // vertical line
  EXPECT_TRUE(is_color(img, fig.data_to_pixel(0, 0, 7.0, 0.8), kWhiteC));  // empty space
  EXPECT_TRUE(is_color(img, fig.data_to_pixel(0, 0, 7.0, 0.2), kWhiteC));
}

TEST(Figure, PanelsMapIntoTheirOwnCells) {
  Figure fig(1, 2, 800, 300);
  fig.panel(0, 1).xlim(0, 1).ylim(0, 1).legend(false).line({0, 1}, {0.5, 0.5}, "", kGreen,
                                                           LineStyle::kSolid, 3);
  const cv::Rect left = fig.plot_area(0, 0), right = fig.plot_area(0, 1);
  EXPECT_LT(left.x + left.width, right.x);
  const cv::Mat img = fig.render();
  const cv::Point2d p = fig.data_to_pixel(0, 1, 0.5, 0.5);
  EXPECT_TRUE(right.contains(cv::Point(static_cast<int>(p.x), static_cast<int>(p.y))));
  EXPECT_TRUE(is_color(img, p, kGreen));
  // The same data position in the empty left panel stays white.
  EXPECT_TRUE(is_color(img, {left.x + left.width / 2.0, left.y + left.height / 2.0}, kWhiteC));
}

TEST(Figure, NonFiniteSamplesBreakTheLine) {
  Figure fig(1, 1, 600, 400);
  fig.panel(0, 0).xlim(0, 4).ylim(0, 1).legend(false).line(
      {0, 1, 2, 3, 4}, {0.5, 0.5, NAN, 0.5, 0.5}, "", kRed, LineStyle::kSolid, 3);
  const cv::Mat img = fig.render();
  EXPECT_TRUE(is_color(img, fig.data_to_pixel(0, 0, 0.5, 0.5), kRed));
  EXPECT_TRUE(is_color(img, fig.data_to_pixel(0, 0, 2.0, 0.5), kWhiteC));  // the gap
  EXPECT_TRUE(is_color(img, fig.data_to_pixel(0, 0, 3.5, 0.5), kRed));
}

TEST(Figure, AutoRangeContainsTheDataAndLegendIsDrawn) {
  Figure fig(1, 1, 600, 400);
  fig.panel(0, 0).line({0, 55}, {-3.2, 31.0}, "series");
  const auto [x0, x1] = fig.panel(0, 0).x_range();
  const auto [y0, y1] = fig.panel(0, 0).y_range();
  EXPECT_LE(x0, 0.0);
  EXPECT_GE(x1, 55.0);
  EXPECT_LT(y0, -3.2);
  EXPECT_GT(y1, 31.0);
  // Legend sample line sits in the top-right corner of the plot area, in the series colour.
  const cv::Mat img = fig.render();
  const cv::Rect area = fig.plot_area(0, 0);
  const cv::Mat corner = img(cv::Rect(area.x + area.width / 2, area.y, area.width / 2, 40));
  cv::Mat mask;
  cv::inRange(corner, cv::Scalar(kBlue.b - 30, kBlue.g - 30, kBlue.r - 30),
              cv::Scalar(kBlue.b + 30, kBlue.g + 30, kBlue.r + 30), mask);
  EXPECT_GT(cv::countNonZero(mask), 20);
}

TEST(Figure, BadArgumentsAndUnwritablePathsThrow) {
  EXPECT_THROW(Figure(0, 1, 100, 100), std::invalid_argument);
  Figure fig(1, 1, 100, 100);
  EXPECT_THROW(fig.panel(1, 0), std::out_of_range);
  EXPECT_THROW(fig.panel(0, 0).line({1, 2}, {1}), std::invalid_argument);
  EXPECT_THROW(fig.save("/nonexistent_dir/x.png"), std::runtime_error);
}

}  // namespace
}  // namespace sp::plot
