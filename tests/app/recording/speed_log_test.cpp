// The import speed log under hostile files (issue 15): bounded line length and row count,
// finite and plausible values, clipped tokens, FILE:LINE in every refusal.
#include "app/recording/speed_log.h"

#include <gtest/gtest.h>

#include <fstream>

#include "nets/dataset/types.h"
#include "support/hostile_inputs.h"
#include "support/temp_dir.h"

namespace sp::rec {
namespace {

class SpeedLogBounds : public ::testing::Test {
 protected:
  std::string refusal(const std::string& text) {
    std::ofstream(path_, std::ios::binary) << text;
    try {
      (void)read_speed_log(path_);
    } catch (const data::DatasetError& e) {
      return e.what();
    }
    ADD_FAILURE() << "accepted";
    return {};
  }
  sp::test::TempDir dir_{"sp_speedlog"};
  const std::string path_ = dir_.file("speed.csv");
};

TEST_F(SpeedLogBounds, AHugeLineIsRefusedAfterTheBoundNotReadWhole) {
  EXPECT_EQ(refusal(test::csv_with_huge_line("t_s,speed_mps\n0,1", 64u << 20, '7')),
            path_ + ":3: line longer than 4096 characters (refused)");
}

TEST_F(SpeedLogBounds, NonFiniteAndImplausibleValuesAreRefusedWithTheirLine) {
  EXPECT_EQ(refusal("t_s,speed_mps\n0,1\n1,inf\n"), path_ + ":3: speed_mps: 'inf' is not a finite number");
  EXPECT_EQ(refusal("t_s,speed_mps\n0,1\n1,1e300\n"), path_ + ":3: speed_mps: above 150 m/s (refused)");
  EXPECT_EQ(refusal("t_s,speed_mps\n0,1\n1e300,1\n"), path_ + ":3: t_s: beyond 1e9 s (refused)");
  EXPECT_EQ(refusal("t_s,speed_mps\r\n0,1\r\n1,-2\r\n"), path_ + ":3: speed_mps: negative speed");
}

TEST_F(SpeedLogBounds, OffendingTokensAreClipped) {
  const std::string msg = refusal("t_s,speed_mps\n0," + std::string(4000, 'x') + "\n");
  EXPECT_LT(msg.size(), path_.size() + 160) << msg;
  EXPECT_NE(msg.find("(4000 bytes)"), std::string::npos) << msg;
  const std::string header = refusal(std::string(3000, 'h') + "\n");
  EXPECT_LT(header.size(), path_.size() + 160) << header;
}

TEST_F(SpeedLogBounds, AWellFormedLogReadsAsBefore) {
  std::ofstream(path_) << "t_s,speed_mps\n0,0\n\n0.5,1.5\n1,3\n";
  const auto log = read_speed_log(path_);
  ASSERT_EQ(log.size(), 3u);
  EXPECT_DOUBLE_EQ(speed_at(log, 0.75), 2.25);
  EXPECT_DOUBLE_EQ(speed_at(log, 9.0), 3.0);
}

}  // namespace
}  // namespace sp::rec
