// candump log: exact line format, write -> read back equal, refusals with line numbers, and
// can-utils' log2asc accepting what we write.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "vehicle_io/can/candump_log.h"

namespace sp::can {
namespace {

std::vector<LogEntry> sample() {
  std::vector<LogEntry> v;
  CanFrame a;
  a.id = 0x123;
  a.dlc = 4;
  a.data = {0xDE, 0xAD, 0xBE, 0xEF};
  v.push_back({1436509052249713, "vcan0", a});
  CanFrame b;
  b.id = 0x12345678 & kExtendedIdMask;
  b.extended = true;
  b.dlc = 2;
  b.data = {0x00, 0x11};
  v.push_back({1436509052259713, "vcan0", b});
  CanFrame c;
  c.id = 0x7FF;
  c.rtr = true;
  v.push_back({1436509052269713, "can1", c});
  CanFrame d;
  d.id = 0x0A0;
  d.dlc = 0;
  v.push_back({5, "vcan0", d});
  return v;
}

TEST(CanCandumpLog, FormatsLinesExactlyLikeCandump) {
  const auto v = sample();
  EXPECT_EQ(format_candump_line(v[0]), "(1436509052.249713) vcan0 123#DEADBEEF");
  EXPECT_EQ(format_candump_line(v[1]), "(1436509052.259713) vcan0 12345678#0011");
  EXPECT_EQ(format_candump_line(v[2]), "(1436509052.269713) can1 7FF#R");
  EXPECT_EQ(format_candump_line(v[3]), "(0000000000.000005) vcan0 0A0#");
  EXPECT_EQ(stamp_to_us(12.3456785), 12345679);
}

TEST(CanCandumpLog, WritesAndReadsBackEqual) {
  std::stringstream log;
  CandumpWriter w(log);
  for (const auto& e : sample()) w.write(e);
  EXPECT_EQ(w.lines(), 4u);
  EXPECT_EQ(read_candump_log(log, "mem"), sample());
}

TEST(CanCandumpLog, AcceptsCanUtilsVariants) {
  std::string err;
  const auto e = parse_candump_line("(1.000001) can0 1ab#de.ad.be.ef\r", err);
  ASSERT_TRUE(e.has_value()) << err;
  EXPECT_EQ(e->frame.id, 0x1ABu);
  EXPECT_EQ(e->frame.dlc, 4);
  EXPECT_EQ(e->frame.data[3], 0xEF);
  const auto errf = parse_candump_line("(1.000001) can0 20000004#0004000000000000", err);
  ASSERT_TRUE(errf.has_value()) << err;
  EXPECT_TRUE(errf->frame.error_frame);
  EXPECT_EQ(format_candump_line(*errf), "(0000000001.000001) can0 20000004#0004000000000000");
}

TEST(CanCandumpLog, RefusesMalformedLinesWithLineNumbers) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"1.000000 can0 123#00", "expected '('"},
      {"(1.0000) can0 123#00", "6 digits"},
      {"(1.000000) can0 123", "ID#DATA"},
      {"(1.000000) can0 1234#00", "3 (standard) or 8"},
      {"(1.000000) can0 800#00", "exceeds 0x7FF"},
      {"(1.000000) can0 123#0", "odd number"},
      {"(1.000000) can0 123#0G", "bad hex"},
      {"(1.000000) can0 123#000102030405060708", "more than 8"},
      {"(1.000000) can0 123##1DEAD", "CAN FD"},
      {"(1.000000) can0", "interface and frame"},
  };
  for (const auto& [line, reason] : bad) {
    std::istringstream in("(1.000000) can0 123#00\n\n" + line + "\n");
    try {
      (void)read_candump_log(in, "x.log");
      ADD_FAILURE() << "accepted: " << line;
    } catch (const CandumpError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("x.log:3: ", 0), 0u) << what;
      EXPECT_NE(what.find(reason), std::string::npos) << line << " -> " << what;
    }
  }
}

TEST(CanCandumpLog, Log2ascReadsOurLog) {
  if (std::system("command -v log2asc >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "log2asc (can-utils) not installed";
  }
  const auto dir =
      std::filesystem::temp_directory_path() / ("sp_can_log2asc_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto log_path = dir / "frames.log";
  const auto asc_path = dir / "frames.asc";
  {
    std::ofstream out(log_path);
    CandumpWriter w(out);
    for (const auto& e : sample()) {
      if (e.interface == "vcan0") w.write(e);
    }
  }
  const std::string cmd = "log2asc -I " + log_path.string() + " -O " + asc_path.string() + " vcan0";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream asc(asc_path);
  const std::string text((std::istreambuf_iterator<char>(asc)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("123             Rx   d 4 DE AD BE EF"), std::string::npos) << text;
  EXPECT_NE(text.find("12345678x       Rx   d 2 00 11"), std::string::npos) << text;
  EXPECT_NE(text.find(" A0              Rx   d 0"), std::string::npos) << text;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sp::can
