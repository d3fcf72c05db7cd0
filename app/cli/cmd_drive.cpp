// `speedpilot drive --can IFACE --camera DEV|FILE|pipe:PATH`: the real-car entry point (the one
// runtime on the CAN vehicle port, app/drive/drive_session.h), and `speedpilot car-sim --can
// IFACE`: the simulated car as the other end of the bus.
//
// Time: on a real bus both run on the wall clock, one control tick per 10 ms (the only
// wall-clock reads of the product: a car lives in real time). `drive --can-log FILE` replays a
// candump log of the car's messages as the bus instead (vehicle_io/can/log_replay_bus.h), on a
// simulated clock advanced 10 ms per tick, so a recorded drive is deterministic; `--tx-log`
// writes the frames the app sends in candump format (log2asc / canplayer read it).
// Ctrl-C (SIGINT) ends either cleanly: drive sends disabled zero requests and a "disengaged"
// heartbeat before exiting 0 and prints its summary.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <memory>
#include <thread>

#include "app/cli/commands.h"
#include "app/drive/car_sim_session.h"
#include "app/drive/drive_session.h"
#include "app/runlog/run_log.h"
#include "runtime/sim/track_map.h"
#include "vehicle_io/camera/device_source.h"
#include "vehicle_io/camera/frame_pipe.h"
#include "vehicle_io/camera/video_file_source.h"
#include "vehicle_io/can/log_replay_bus.h"
#include "vehicle_io/can/socketcan_bus.h"
#ifdef SPEEDPILOT_HAS_NETS
#include "runtime/net_policy.h"
#endif

namespace sp::app {
namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_sigint(int) { g_stop = 1; }

/// The wall clock since the start of the process (real car / real bus only).
class SteadyClock final : public Clock {
 public:
  [[nodiscard]] double now_s() const override {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }

 private:
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

/// Paces a loop at a fixed period on the wall clock.
class Pacer {
 public:
  explicit Pacer(double period_s) : period_(std::chrono::duration<double>(period_s)) {}
  void wait() {
    next_ += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period_);
    std::this_thread::sleep_until(next_);
  }

 private:
  std::chrono::duration<double> period_;
  std::chrono::steady_clock::time_point next_ = std::chrono::steady_clock::now();
};

std::unique_ptr<io::FrameSource> open_camera(const std::string& spec) {
  if (spec.rfind("pipe:", 0) == 0) return std::make_unique<io::FramePipeSource>(spec.substr(5));
  if (spec.rfind("/dev/", 0) == 0 || (!spec.empty() && spec.find_first_not_of("0123456789") == std::string::npos)) {
    io::DeviceConfig c;
    c.device = spec;
    return std::make_unique<io::DeviceSource>(c);
  }
  io::VideoFileConfig c;
  c.path = spec;
  return std::make_unique<io::VideoFileSource>(c);
}

struct DriveArgs {
  std::string can;
  std::string can_log;
  std::string tx_log;
  std::string camera;
  double camera_period_s = 0.05;
  std::string map;
  std::string log;
  double duration_s = 0.0;
  bool realtime = false;
  std::string speed_model = "speednet", lateral_model = "lateralnet";
};

int run_drive(const DriveArgs& a) {
#ifndef SPEEDPILOT_HAS_NETS
  (void)a;
  throw std::runtime_error("drive: this build has no networks (configure with -DSPEEDPILOT_BUILD_NETS=ON)");
#else
  if (a.can.empty() == a.can_log.empty()) throw CLI::ValidationError("drive", "give exactly one of --can, --can-log");
  auto model = [](const std::string& m) { return m.find('/') == std::string::npos ? asset_path("assets/models/" + m) : m; };
  rt::Policies policies;
  policies.speed = std::make_unique<rt::NetSpeedPolicy>(model(a.speed_model), false);
  policies.lateral = std::make_unique<rt::NetLateralPolicy>(model(a.lateral_model));
  std::optional<sim::Track> track;
  std::unique_ptr<rt::TrackMap> map;
  if (!a.map.empty()) {
    track.emplace(sim::Track::load(a.map));
    map = std::make_unique<rt::TrackMap>(*track);
  }
  rt::FrameSourceCamera camera(open_camera(a.camera), a.camera_period_s);

  // The bus and the clock: a real interface on the wall clock, or a recorded log on a
  // simulated clock.
  SimClock sim_clock;
  SteadyClock wall_clock;
  std::ofstream tx_out;
  std::unique_ptr<can::CandumpWriter> tx_writer;
  if (!a.tx_log.empty()) {
    tx_out.open(a.tx_log);
    if (!tx_out) throw std::runtime_error("cannot write " + a.tx_log);
    tx_writer = std::make_unique<can::CandumpWriter>(tx_out);
  }
  std::ifstream log_in;
  std::unique_ptr<can::CanBus> bus;
  can::LogReplayBus* replay = nullptr;
  const Clock* clock = &wall_clock;
  if (!a.can_log.empty()) {
    log_in.open(a.can_log);
    if (!log_in) throw std::runtime_error(a.can_log + ": cannot open candump log");
    auto r = std::make_unique<can::LogReplayBus>(log_in, a.can_log, sim_clock, tx_writer.get());
    replay = r.get();
    bus = std::move(r);
    clock = &sim_clock;
  } else {
    bus = std::make_unique<can::SocketCanBus>(a.can);
  }

  DriveOptions o;
  o.dbc_file = asset_path(o.dbc_file);
  o.loop.tree_file = asset_path(o.loop.tree_file);
  o.loop.speed_controller_file = asset_path(o.loop.speed_controller_file);
  o.loop.first_policy_dt_s = a.camera_period_s;
  DriveSession session(*bus, *clock, &camera, std::move(policies), map.get(), o);
  std::unique_ptr<runlog::RunLogWriter> log;
  if (!a.log.empty()) {
    runlog::RunLogHeader h;
    h.track = track ? track->name() : "";
    h.policy = "net (drive)";
    log = std::make_unique<runlog::RunLogWriter>(a.log, h);
    session.loop().set_observer([&](const rt::TickRecord& r) { log->write(r); });
  }
  std::signal(SIGINT, on_sigint);
  std::printf("drive: bus %s, camera %s%s\n", bus->name().c_str(), a.camera.c_str(),
              map ? (", map " + a.map).c_str() : ", no map");
  Pacer pacer(o.nominal_dt_s);
  const bool paced = a.can_log.empty() || a.realtime;
  const char* why = "end of input";
  while (true) {
    if (g_stop) {
      why = "Ctrl-C";
      break;
    }
    if (session.finished() || (replay && replay->exhausted())) break;
    if (a.duration_s > 0 && clock->now_s() >= a.duration_s) {
      why = "duration";
      break;
    }
    session.tick();
    if (paced) pacer.wait();
    if (!a.can_log.empty()) sim_clock.advance_s(o.nominal_dt_s);
  }
  session.finish();
  const DriveSummary& s = session.summary();
  std::printf("drive: stopped (%s) at t = %.2f s: %llu ticks, %llu frames, engaged %.1f s, %llu interventions, "
              "final state %s; commands zeroed and disengage sent\n",
              why, clock->now_s(), static_cast<unsigned long long>(s.ticks),
              static_cast<unsigned long long>(s.frames), s.engaged_s,
              static_cast<unsigned long long>(s.interventions), s.end_state.c_str());
  if (replay && replay->bad_lines() > 0)
    std::fprintf(stderr, "drive: %llu bad line(s) skipped in the log, first: %s\n",
                 static_cast<unsigned long long>(replay->bad_lines()), replay->first_error().c_str());
  return 0;
#endif
}

struct CarSimArgs {
  std::string can;
  std::string track;
  unsigned long long seed = 1;
  std::string camera_pipe;
  double duration_s = 0.0;
};

int run_car_sim(const CarSimArgs& a) {
  const sim::Track track = sim::Track::load(a.track.empty() ? asset_path("assets/tracks/test_track.yaml") : a.track);
  can::SocketCanBus bus(a.can);
  std::unique_ptr<io::FramePipeWriter> pipe;
  if (!a.camera_pipe.empty()) pipe = std::make_unique<io::FramePipeWriter>(a.camera_pipe);
  CarSimOptions o;
  o.seed = a.seed;
  o.dbc_file = asset_path(o.dbc_file);
  o.car.op.engage_at_s = 1.0;  // the safety driver engages, then hands off
  o.car.op.takeover_when_rolling = true;
  CarSimSession car(track, bus, o, [&](const rt::CameraFrame& f) {
    if (pipe) pipe->write(f.image, f.sequence, f.stamp_s);
  });
  std::signal(SIGINT, on_sigint);
  std::printf("car-sim: track %s on %s, seed %llu\n", track.name().c_str(), a.can.c_str(), a.seed);
  Pacer pacer(o.car.sim.physics_dt_s);
  int laps = 0;
  while (!g_stop && (a.duration_s <= 0 || car.clock().now_s() < a.duration_s)) {
    car.sense();
    pacer.wait();  // the app answers within the period
    car.execute();
    if (const auto& l = car.car().last_step().lap_finished) {
      ++laps;
      std::printf("car-sim: lap %d %.1f s %s\n", laps, l->time_s(), l->valid() ? "valid" : "FAILED");
    }
  }
  std::printf("car-sim: stopped at t = %.1f s after %d lap(s)\n", car.clock().now_s(), laps);
  return 0;
}

}  // namespace

void register_drive(CLI::App& app) {
  auto a = std::make_shared<DriveArgs>();
  CLI::App* cmd = app.add_subcommand("drive", "Drive a car over CAN: camera + networks + supervisor + tree");
  cmd->add_option("--can", a->can, "SocketCAN interface (can0, vcan0)");
  cmd->add_option("--can-log", a->can_log, "Replay a candump log of the car's messages as the bus (no interface)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--tx-log", a->tx_log, "Write the frames the app sends as a candump log");
  cmd->add_option("--camera", a->camera, "V4L2 device (/dev/video0 or 0), video file, or pipe:PATH")->required();
  cmd->add_option("--camera-period", a->camera_period_s, "Camera period [s]")->capture_default_str();
  cmd->add_option("--map", a->map, "Track file of the mapped course (zone caps, curve preview, lane fallback)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--log", a->log, "Write the run log (JSON lines)");
  cmd->add_option("--duration", a->duration_s, "Stop after this long [s] (0: until Ctrl-C or end of input)");
  cmd->add_flag("--realtime", a->realtime, "Pace a --can-log replay at 100 Hz on the wall clock");
  cmd->add_option("--speed-model", a->speed_model, "SpeedNet model")->capture_default_str();
  cmd->add_option("--lateral-model", a->lateral_model, "LateralNet model")->capture_default_str();
  cmd->callback([a] {
    const int rc = run_drive(*a);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });

  auto c = std::make_shared<CarSimArgs>();
  CLI::App* car = app.add_subcommand("car-sim", "Run the simulated car as the other end of a CAN bus");
  car->add_option("--can", c->can, "SocketCAN interface (vcan0)")->required();
  car->add_option("--track", c->track, "Track file (default: assets/tracks/test_track.yaml)");
  car->add_option("--seed", c->seed, "Scenario seed")->capture_default_str();
  car->add_option("--camera-pipe", c->camera_pipe, "Write the forward camera into this FIFO (drive --camera pipe:PATH)");
  car->add_option("--duration", c->duration_s, "Stop after this long [s] (0: until Ctrl-C)");
  car->callback([c] {
    const int rc = run_car_sim(*c);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace sp::app
