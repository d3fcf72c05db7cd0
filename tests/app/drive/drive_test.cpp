// `speedpilot drive` and `speedpilot car-sim` as two runtime instances on one virtual bus (what
// the two processes do over vcan0 where it exists), and `drive` against a recorded car: a video
// file plus a candump log of the car's messages as input gives correctly framed command
// messages (decoded with the project's DBC, checked by a receiving MessageChecker and by
// can-utils' log2asc where installed), and Ctrl-C ends with disabled zero commands and a
// disengage message.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <opencv2/videoio.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include "app/drive/car_sim_session.h"
#include "app/drive/drive_session.h"
#include "runtime/sim/oracle_policy.h"
#include "runtime/sim/sim_run.h"
#include "runtime/sim/track_map.h"
#include "support/temp_dir.h"
#include "vehicle_io/camera/video_file_source.h"
#include "vehicle_io/can/candump_log.h"
#include "vehicle_io/can/dbc_load.h"
#include "vehicle_io/can/log_replay_bus.h"
#include "vehicle_io/can/message_checker.h"
#include "vehicle_io/can/virtual_bus.h"
#ifdef SPEEDPILOT_TEST_HAS_NETS
#include "runtime/net_policy.h"
#endif

namespace sp::app {
namespace {

namespace fs = std::filesystem;

/// Frames handed over in-process (the pipe between the two processes, in a test).
struct QueueCamera final : rt::CameraSource {
  std::deque<rt::CameraFrame> frames;
  std::optional<rt::CameraFrame> poll(double) override {
    if (frames.empty()) return std::nullopt;
    rt::CameraFrame f = std::move(frames.front());
    frames.pop_front();
    return f;
  }
};

rt::LoopConfig loop_config() { return rt::LoopConfig{}; }

rt::Policies policies_for(const sim::SimSession& car_session, bool nets) {
  rt::Policies p;
#ifdef SPEEDPILOT_TEST_HAS_NETS
  if (nets) {
    p.speed = std::make_unique<rt::NetSpeedPolicy>("assets/models/speednet", false);
    p.lateral = std::make_unique<rt::NetLateralPolicy>("assets/models/lateralnet");
    return p;
  }
#endif
  (void)nets;
  // The oracle bound to the car's session: a stand-in for the networks in a build without them.
  const sim::DriverStyle& style = sim::driver_style("normal");
  p.speed = std::make_unique<rt::OracleSpeedPolicy>(car_session, style);
  p.lateral = std::make_unique<rt::OracleLateralPolicy>(car_session, style);
  return p;
}

bool nets_built() { return rt::net_policy_built(); }

struct Pair {
  const sim::Track& track;
  can::VirtualBus bus{"vcan0"};
  std::unique_ptr<can::VirtualBusEndpoint> car_end = bus.connect();
  std::unique_ptr<can::VirtualBusEndpoint> app_end = bus.connect();
  QueueCamera camera;
  cv::VideoWriter* video = nullptr;
  std::unique_ptr<CarSimSession> car;
  rt::TrackMap map{track};
  std::unique_ptr<DriveSession> drive;

  explicit Pair(const sim::Track& t, std::uint64_t seed = 5) : track(t) {
    CarSimOptions co;
    co.seed = seed;
    co.car.op.engage_at_s = 1.0;
    co.car.op.takeover_when_rolling = true;
    car = std::make_unique<CarSimSession>(track, *car_end, co, [this](const rt::CameraFrame& f) {
      camera.frames.push_back(f);
      if (video) video->write(f.image);
    });
    DriveOptions o;
    o.loop = loop_config();
    drive = std::make_unique<DriveSession>(*app_end, car->clock(), &camera,
                                           policies_for(car->car().session(), nets_built()), &map, o);
  }
  void tick() {
    car->sense();
    drive->tick();
    car->execute();
  }
};

TEST(DrivePair, DriveAndCarSimDriveALapTogetherOverTheVirtualBus) {
  const sim::Track track = sim::Track::load("assets/tracks/test_track.yaml");
  Pair pair(track);
  std::optional<sim::LapRecord> lap;
  int ticks = 0, engaged = 0;
  while (!lap && pair.car->clock().now_s() < 150.0) {
    pair.tick();
    ++ticks;
    if (pair.drive->loop().outputs().decision.active) ++engaged;
    lap = pair.car->car().last_step().lap_finished;
  }
  ASSERT_TRUE(lap.has_value()) << "no lap in 150 s";
  std::printf("lap %.1f s over the bus (%s), engaged %.1f %%\n", lap->time_s(), nets_built() ? "networks" : "oracle",
              100.0 * engaged / ticks);
  EXPECT_TRUE(lap->valid());
  EXPECT_EQ(lap->count(sim::LapEvent::Kind::Collision), 0);
  EXPECT_EQ(pair.drive->summary().interventions, 0u);
  EXPECT_GE(static_cast<double>(engaged) / ticks, 0.95);
  const sup::BusHealth h = rt::supervisor_bus_health(pair.drive->vehicle().health());
  EXPECT_EQ(h.counter_errors_total, 0u);
  EXPECT_EQ(h.checksum_errors_total, 0u);
}

/// Records 12 s of a car-sim run: the car's frames (candump log) and its camera (MJPG video).
void record_car(const sim::Track& track, const fs::path& log, const fs::path& video_path) {
  Pair pair(track, 9);
  const can::Database db = can::load_dbc_file("assets/can/speedpilot.dbc", {.strict = true});
  std::ofstream out(log);
  can::CandumpWriter writer(out);
  pair.bus.set_tap([&](const can::CanFrame& f) {
    const can::Message* m = db.find(f.id, f.extended);
    if (m != nullptr && m->sender != "SPEEDPILOT") writer.write(pair.car->clock().now_s(), "can0", f);
  });
  cv::VideoWriter video(video_path.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 20.0, cv::Size(320, 240));
  ASSERT_TRUE(video.isOpened());
  pair.video = &video;
  while (pair.car->clock().now_s() < 12.0) pair.tick();
  pair.bus.set_tap(nullptr);
}

struct TxCheck {
  std::size_t frames = 0;
  std::map<std::uint32_t, std::size_t> per_id;
  std::uint64_t checker_errors = 0;
  std::optional<can::AccelRequest> last_accel;
  std::optional<can::SteerRequest> last_steer;
  std::optional<can::AppHeartbeat> last_heartbeat;
  bool any_enabled = false;
};

TxCheck check_tx(const fs::path& tx) {
  const can::Database db = can::load_dbc_file("assets/can/speedpilot.dbc", {.strict = true});
  const can::SpeedpilotCodec codec(db);
  can::MessageChecker car_side(db, can::kVehicleNode);
  std::ifstream in(tx);
  TxCheck c;
  for (const can::LogEntry& e : can::read_candump_log(in, tx.string())) {
    ++c.frames;
    ++c.per_id[e.frame.id];
    if (car_side.check(e.frame, static_cast<double>(e.stamp_us) * 1e-6) != can::FrameVerdict::kOk) ++c.checker_errors;
    if (auto a = codec.decode_accel_request(e.frame)) {
      c.last_accel = a;
      c.any_enabled |= a->enable;
    }
    if (auto s = codec.decode_steer_request(e.frame)) c.last_steer = s;
    if (auto h = codec.decode_app_heartbeat(e.frame)) c.last_heartbeat = h;
  }
  return c;
}

class DriveRecorded : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<sp::test::TempDir>("speedpilot_drive");
    track_ = std::make_unique<sim::Track>(sim::Track::load("assets/tracks/test_track.yaml"));
    record_car(*track_, dir_->path() / "car.log", dir_->path() / "camera.avi");
  }
  static void TearDownTestSuite() {
    dir_.reset();
    track_.reset();
  }
  static std::unique_ptr<sp::test::TempDir> dir_;
  static std::unique_ptr<sim::Track> track_;
};
std::unique_ptr<sp::test::TempDir> DriveRecorded::dir_;
std::unique_ptr<sim::Track> DriveRecorded::track_;

TEST_F(DriveRecorded, VideoAndCandumpInputGiveCorrectlyFramedCommands) {
  const fs::path tx = dir_->path() / "tx.log";
  {
    SimClock clock;
    std::ifstream log(dir_->path() / "car.log");
    std::ofstream tx_out(tx);
    can::CandumpWriter writer(tx_out);
    can::LogReplayBus bus(log, dir_->file("car.log"), clock, &writer);
    io::VideoFileConfig vc;
    vc.path = dir_->file("camera.avi");
    rt::FrameSourceCamera camera(std::make_unique<io::VideoFileSource>(vc), 0.05);
    rt::TrackMap map(*track_);
    // A fresh car session only to bind the oracle in a build without networks.
    sim::SimSession oracle_session(*track_, sim::SimConfig{});
    DriveOptions o;
    DriveSession drive(bus, clock, &camera, policies_for(oracle_session, nets_built()), &map, o);
    while (!bus.exhausted() && !drive.finished()) {
      drive.tick();
      clock.advance_s(0.01);
    }
    EXPECT_EQ(bus.bad_lines(), 0u) << bus.first_error();
    EXPECT_GT(drive.summary().frames, 200u);
    EXPECT_GT(drive.summary().engaged_s, 8.0);  // engaged by the recorded button press at 1 s
    drive.finish();
  }
  const TxCheck c = check_tx(tx);
  EXPECT_GT(c.frames, 2000u);
  EXPECT_EQ(c.checker_errors, 0u) << "counters / checksums / dlc as the car checks them";
  EXPECT_EQ(c.per_id.size(), 3u);  // SP_ACCEL_REQUEST, SP_STEER_REQUEST, SP_APP_HEARTBEAT only
  EXPECT_GT(c.per_id.at(160), 1000u);
  EXPECT_TRUE(c.any_enabled);
  ASSERT_TRUE(c.last_accel && c.last_steer && c.last_heartbeat);
  EXPECT_FALSE(c.last_accel->enable);
  EXPECT_EQ(c.last_accel->accel_mps2, 0.0);
  EXPECT_FALSE(c.last_steer->enable);
  EXPECT_EQ(c.last_heartbeat->state, can::AppState::kDisengaged);
  if (fs::exists("/usr/bin/log2asc")) {
    const std::string cmd = "/usr/bin/log2asc -I " + tx.string() + " -O " + dir_->file("tx.asc") + " can0";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    std::ifstream asc(dir_->path() / "tx.asc");
    std::string line;
    std::size_t rows = 0;
    while (std::getline(asc, line)) rows += line.find(" Rx ") != std::string::npos || line.find(" Tx ") != std::string::npos;
    EXPECT_EQ(rows, c.frames) << "log2asc read every frame";
  } else {
    std::printf("log2asc not installed (can-utils): the ASCII export check is skipped\n");
  }
}

TEST_F(DriveRecorded, CtrlCEndsWithZeroCommandsAndADisengageMessage) {
  const fs::path tx = dir_->path() / "tx_sigint.log";
  const fs::path out = dir_->path() / "drive_stdout.txt";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::freopen(out.c_str(), "w", stdout);
    ::execl(SPEEDPILOT_BIN, SPEEDPILOT_BIN, "drive", "--can-log", (dir_->path() / "car.log").c_str(), "--camera",
            (dir_->path() / "camera.avi").c_str(), "--map", "assets/tracks/test_track.yaml", "--realtime", "--tx-log",
            tx.c_str(), static_cast<char*>(nullptr));
    std::_Exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(4000));  // start-up + a few seconds engaged
  ::kill(pid, SIGINT);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by a signal";
  EXPECT_EQ(WEXITSTATUS(status), 0);
  std::ifstream o(out);
  const std::string text((std::istreambuf_iterator<char>(o)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("stopped (Ctrl-C)"), std::string::npos) << text;
  const TxCheck c = check_tx(tx);
  EXPECT_EQ(c.checker_errors, 0u);
  ASSERT_TRUE(c.last_accel && c.last_steer && c.last_heartbeat);
  EXPECT_FALSE(c.last_accel->enable);
  EXPECT_EQ(c.last_accel->accel_mps2, 0.0);
  EXPECT_FALSE(c.last_steer->enable);
  EXPECT_EQ(c.last_heartbeat->state, can::AppState::kDisengaged);
}

}  // namespace
}  // namespace sp::app
