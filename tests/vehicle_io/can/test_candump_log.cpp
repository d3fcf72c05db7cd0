// candump log: exact line format, write -> read back equal, refusals with line numbers, and
// can-utils' log2asc accepting what we write.
#include <gtest/gtest.h>

#include <malloc.h>

#include <atomic>
#include <cstdio>
#include <cstring>
#include <new>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/temp_dir.h"
#include "vehicle_io/can/candump_log.h"

// Heap accounting for the streaming test: bytes currently allocated through operator new.
std::atomic<std::int64_t> g_live_bytes{0};

void* operator new(std::size_t n) {
  void* p = std::malloc(n == 0 ? 1 : n);
  if (p == nullptr) throw std::bad_alloc();
  g_live_bytes += static_cast<std::int64_t>(malloc_usable_size(p));
  return p;
}
void operator delete(void* p) noexcept {
  if (p == nullptr) return;
  g_live_bytes -= static_cast<std::int64_t>(malloc_usable_size(p));
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept { operator delete(p); }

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
      {"1.000000 can0 123#00", "expected '(' timestamp, interface and ID#DATA (candump -l format)"},
      {"(1.0000) can0 123#00", "6 (microseconds) or 9 (nanoseconds) digits"},
      {"(1.000000) can0 123", "ID#DATA"},
      {"(1.000000) can0 1234#00", "3 (standard) or 8"},
      {"(1.000000) can0 800#00", "exceeds 0x7FF"},
      {"(1.000000) can0 123#0", "odd number"},
      {"(1.000000) can0 123#0G", "bad hex digit 'G' in data"},
      {"(1.000000) can0 123#000102030405060708", "more than 8"},
      {"(1.000000) can0 123##GDEAD", "flags nibble"},
      {"(1.000000) can0 123#1122334455667788_3", "_X needs 8 data bytes (R8) and X in 9..F"},
      {"(1.000000) can0 123#R9", "bad remote frame length '9' (R0..R8)"},
      {"(1.000000) can0 12345#00", "CAN XL frames"},
      {"(1.000000) can0 123#00 X", "after the frame (candump -x writes R or T)"},
      {"(1.0000000) can0 123#00", "6 (microseconds) or 9 (nanoseconds) digits"},
      {"  can0  123   [4]  DE AD", "expected 4 data bytes, byte 3 is ''"},
      {"  can0  123   4  DE AD", "expected the length [N] after the id (candump's plain output)"},
      {"can0 123#00", "expected '(' timestamp before the interface (candump -l format)"},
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
  const sp::test::TempDir dir{"sp_can_log2asc"};
  const auto log_path = dir.path() / "frames.log";
  const auto asc_path = dir.path() / "frames.asc";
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
}

// ---- issue 15: every format can-utils writes -------------------------------------------

std::vector<LogEntry> read_file(const std::string& name, CandumpReadStats* stats = nullptr,
                                std::vector<std::string>* bad = nullptr) {
  std::ifstream in("tests/data/candump/" + name);
  EXPECT_TRUE(in) << name;
  std::vector<LogEntry> out;
  const CandumpReadStats s = read_candump(
      in, name, {}, [&](const LogEntry& e) { out.push_back(e); },
      [&](const std::string& m) {
        if (bad != nullptr) bad->push_back(m);
      });
  if (stats != nullptr) *stats = s;
  return out;
}

// Regression: `candump -l can0 vcan0` pads names; that was "bad hex digit in data".
TEST(CanCandumpLog, ReadsPaddedInterfaceNames) {
  const auto v = read_file("l_padded_interfaces.log");
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v[0].interface, "can0");
  EXPECT_EQ(v[1].interface, "vcan0");
  EXPECT_EQ(v[0].frame.dlc, 4);
}

// Regression: `candump -l -x` appends R / T; that was refused.
TEST(CanCandumpLog, ReadsAndWritesTheDirectionSuffix) {
  const auto v = read_file("lx_direction.log");
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0].direction, 'R');
  EXPECT_EQ(v[1].direction, 'T');
  EXPECT_EQ(format_candump_line(v[1]), "(1436509052.259713) can0 321#0102030405060708 T");
}

// Regression: DROPCOUNT lines refused the log.
TEST(CanCandumpLog, CountsDropcountLines) {
  CandumpReadStats s;
  const auto v = read_file("dropcount.log", &s);
  EXPECT_EQ(v.size(), 3u);
  EXPECT_EQ(s.dropcount_lines, 2u);
  EXPECT_EQ(s.dropped_frames, 4u);
  EXPECT_EQ(s.bad_lines, 0u);
}

// Regression: "123#R8" was written back as "123#R"; the _C raw dlc suffix was refused.
TEST(CanCandumpLog, RemoteFramesAndRawDlcRoundTrip) {
  const auto v = read_file("len8_dlc_and_remote.log");
  ASSERT_EQ(v.size(), 5u);
  EXPECT_EQ(v[0].frame.len8_dlc, 0xC);
  EXPECT_EQ(to_compact_string(v[0].frame), "321#0102030405060708_C");
  EXPECT_TRUE(v[1].frame.rtr);
  EXPECT_EQ(to_compact_string(v[1].frame), "123#R");
  EXPECT_EQ(to_compact_string(v[2].frame), "123#R4");
  EXPECT_EQ(v[3].frame.dlc, 8);
  EXPECT_EQ(to_compact_string(v[3].frame), "321#R8");
  EXPECT_EQ(to_compact_string(v[4].frame), "321#R8_F");
}

TEST(CanCandumpLog, ReadsCanFdFramesWithTheirFlags) {
  const auto v = read_file("fd_frames.log");
  ASSERT_EQ(v.size(), 4u);
  EXPECT_TRUE(v[0].frame.fd);
  EXPECT_EQ(v[0].frame.fd_flags, kFdFlagBrs);
  EXPECT_EQ(v[0].frame.dlc, 12);
  EXPECT_EQ(v[2].frame.fd_flags, kFdFlagBrs | kFdFlagEsi);
  EXPECT_EQ(v[3].frame.dlc, 64);
  EXPECT_TRUE(v[3].frame.extended);
  EXPECT_EQ(to_compact_string(v[0].frame), "456##1000102030405060708090A0B");
}

TEST(CanCandumpLog, ReadsNanosecondAndRelativeStamps) {
  const auto v = read_file("nanoseconds.log");
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0].stamp_us, 1436509052249713);
  EXPECT_EQ(v[0].stamp_sub_us_ns, 123);
  EXPECT_EQ(format_candump_line(v[0]), "(1436509052.249713123) can0 123#DEADBEEF");
  const auto z = read_file("zero_relative.log");
  ASSERT_EQ(z.size(), 2u);
  EXPECT_EQ(z[1].stamp_us, 10012);
}

// Regression: the plain `candump can0` output was refused with no hint of the format.
TEST(CanCandumpLog, ReadsThePlainCandumpOutput) {
  const auto v = read_file("plain.txt");
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(to_compact_string(v[0].frame), "123#DEADBEEF");
  EXPECT_EQ(to_compact_string(v[1].frame), "12345678#0011");
  EXPECT_EQ(to_compact_string(v[2].frame), "123#R4");
  const auto x = read_file("plain_ta_x_fd.txt");
  ASSERT_EQ(x.size(), 3u);
  EXPECT_EQ(x[0].stamp_us, 1436509052249713);
  EXPECT_EQ(x[1].direction, 'T');
  EXPECT_EQ(to_compact_string(x[2].frame), "456##1000102030405060708090A0B");
  const auto d = read_file("plain_date_ascii_error.txt");
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].stamp_us, 1436509052249713);  // -t A date, read as UTC
  EXPECT_TRUE(d[1].frame.error_frame);
}

// Regression: one bad line meant no output at all.
TEST(CanCandumpLog, ReportsBadLinesWithTheirNumberAndGoesOn) {
  std::istringstream in("(1.000000) can0 123#00\nnonsense here\n(2.000000) can0 123#0G\n"
                        "(3.000000) can0 123#01\n");
  std::vector<std::string> bad;
  std::vector<LogEntry> got;
  const CandumpReadStats s = read_candump(
      in, "x.log", {}, [&](const LogEntry& e) { got.push_back(e); },
      [&](const std::string& m) { bad.push_back(m); });
  EXPECT_EQ(got.size(), 2u);
  EXPECT_EQ(s.bad_lines, 2u);
  ASSERT_EQ(bad.size(), 2u);
  EXPECT_EQ(bad[0].rfind("x.log:2: ", 0), 0u) << bad[0];
  EXPECT_EQ(bad[1], "x.log:3: bad hex digit 'G' in data");
  std::istringstream again("(1.000000) can0 123#00\nnonsense here\n(3.000000) can0 123#01\n");
  try {
    (void)read_candump(again, "x.log", {.strict = true}, [](const LogEntry&) {});
    FAIL() << "strict read went on";
  } catch (const CandumpError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("x.log:2: ", 0), 0u) << e.what();
  }
}

TEST(CanCandumpLog, OverlongLineIsReportedNotStored) {
  std::istringstream in("(1.000000) can0 123#" + std::string(1u << 20, '0') + "\n(2.000000) can0 123#01\n");
  std::vector<std::string> bad;
  int frames = 0;
  (void)read_candump(in, "x.log", {}, [&](const LogEntry&) { ++frames; },
                     [&](const std::string& m) { bad.push_back(m); });
  EXPECT_EQ(frames, 1);
  ASSERT_EQ(bad.size(), 1u);
  EXPECT_EQ(bad[0], "x.log:1: line longer than 4096 bytes");
}

// A stream that makes `lines` log lines on the fly, so the test holds no log in memory.
class GeneratedLog : public std::streambuf {
 public:
  explicit GeneratedLog(std::uint64_t lines) : left_(lines) {}

 protected:
  int_type underflow() override {
    if (left_ == 0) return traits_type::eof();
    --left_;
    std::snprintf(line_, sizeof line_, "(%010llu.%06llu) can0 123#%016llX\n",
                  static_cast<unsigned long long>(left_ / 1000),
                  static_cast<unsigned long long>(left_ % 1000) * 1000,
                  static_cast<unsigned long long>(left_ * 0x9E3779B97F4A7C15ull));
    setg(line_, line_, line_ + std::strlen(line_));
    return traits_type::to_int_type(*gptr());
  }

 private:
  std::uint64_t left_;
  char line_[96];
};

// Regression: memory was ~2.7x the log size. Streaming keeps one line: a 60 MB log is read
// with a peak heap growth bounded by a few kB (counted by the operator new below).
TEST(CanCandumpLog, StreamsALargeLogInConstantMemory) {
  constexpr std::uint64_t kLines = 1'000'000;  // 46 bytes each: ~46 MB
  GeneratedLog buf(kLines);
  std::istream in(&buf);
  const std::int64_t before = g_live_bytes.load();
  std::int64_t peak = 0;
  std::uint64_t frames = 0;
  const CandumpReadStats s = read_candump(in, "big.log", {}, [&](const LogEntry& e) {
    ++frames;
    if (e.frame.dlc != 8) ADD_FAILURE() << "dlc";
    peak = std::max(peak, g_live_bytes.load() - before);
  });
  EXPECT_EQ(frames, kLines);
  EXPECT_EQ(s.bad_lines, 0u);
  EXPECT_LT(peak, 64 * 1024) << "heap grew by " << peak << " bytes while streaming";
}

// What the writer writes for every frame kind stays readable by log2asc (and by canplayer
// where a vcan0 interface exists to play it to).
TEST(CanCandumpLog, Log2ascAndCanplayerReadEveryFrameKindWeWrite) {
  if (std::system("command -v log2asc >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "log2asc (can-utils) not installed";
  }
  const sp::test::TempDir dir{"sp_can_kinds"};
  const auto log_path = dir.path() / "kinds.log";
  std::size_t written = 0;
  {
    std::ofstream out(log_path);
    CandumpWriter w(out);
    for (const char* f : {"len8_dlc_and_remote.log", "fd_frames.log", "lx_direction.log"}) {
      for (LogEntry e : read_file(f)) {
        e.interface = "vcan0";
        w.write(e);
        ++written;
      }
    }
  }
  const auto asc_path = dir.path() / "kinds.asc";
  const std::string cmd = "log2asc -I " + log_path.string() + " -O " + asc_path.string() + " vcan0";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream asc(asc_path);
  const std::string text((std::istreambuf_iterator<char>(asc)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("321             Rx   r 8"), std::string::npos) << text;
  EXPECT_NE(text.find("CANFD   1 Rx        456"), std::string::npos) << text;
  EXPECT_NE(text.find("321             Tx   d 8 01 02 03 04 05 06 07 08"), std::string::npos) << text;
  if (std::filesystem::exists("/sys/class/net/vcan0") &&
      std::system("command -v canplayer >/dev/null 2>&1") == 0) {
    const std::string play = "canplayer -t -I " + log_path.string() + " vcan0=vcan0";
    EXPECT_EQ(std::system(play.c_str()), 0) << play;
  } else {
    std::printf("canplayer check skipped: no vcan0 interface (modprobe vcan; ip link add vcan0 "
                "type vcan) or no canplayer\n");
  }
  EXPECT_EQ(written, 12u);
}

}  // namespace
}  // namespace sp::can
