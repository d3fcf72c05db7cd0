// Simulator and camera throughput on one core (OpenCV threads off). A "step" is one 100 Hz
// physics step of SimSession with the expert driving; "physics + render" renders the camera on
// every 5th step (20 Hz), as `record` and the closed loop do.
//   build/bin/track_sim_bench [--track assets/tracks/test_track.yaml] [--seconds 3]
#include <opencv2/core.hpp>

#include <chrono>
#include <cstdio>
#include <string>

#include "track_sim/camera_renderer.h"
#include "track_sim/expert_driver.h"
#include "track_sim/sim_session.h"

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

struct Rate {
  double per_s;
  double laps_per_min;
};

Rate run(const sp::sim::Track& track, bool render, double seconds) {
  sp::sim::SimSession session(track, {});
  sp::sim::ExpertDriver expert(track, sp::sim::driver_style("normal"));
  sp::sim::CameraRenderer cam(track);
  cam.set_appearance(sp::sim::Appearance::draw(1));
  std::uint64_t steps = 0, frames = 0;
  int laps = 0;
  const auto t0 = Clock::now();
  while (since(t0) < seconds) {
    for (int i = 0; i < 100; ++i) {
      const auto r = session.step(expert.drive(session.ground_truth(), 0.01));
      if (r.lap_finished) ++laps;
      if (render && ++steps % 5 == 0) {
        const cv::Mat img = cam.render(session.world(), frames++);
        if (img.empty()) return {0, 0};
      } else if (!render) {
        ++steps;
      }
    }
  }
  const double t = since(t0);
  const double sim_s = session.clock().now_s();
  const double lap_len_s = laps > 0 ? sim_s / laps : 0.0;
  return {steps / t, lap_len_s > 0 ? (steps / t) * 0.01 / lap_len_s * 60.0 : 0.0};
}

}  // namespace

int main(int argc, char** argv) {
  std::string track_file = "assets/tracks/test_track.yaml";
  double seconds = 3.0;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::string(argv[i]) == "--track") track_file = argv[i + 1];
    if (std::string(argv[i]) == "--seconds") seconds = std::stod(argv[i + 1]);
  }
  cv::setNumThreads(1);
  const sp::sim::Track track = sp::sim::Track::load(track_file);
  const Rate physics = run(track, false, seconds);
  std::printf("physics + expert, no camera : %8.0f steps/s  (%.0f x real time), %.0f laps/min (target >= 100)\n",
              physics.per_s, physics.per_s * 0.01, physics.laps_per_min);
  // Render alone, on a moving scene recorded once.
  sp::sim::SimSession session(track, {});
  sp::sim::ExpertDriver expert(track, sp::sim::driver_style("normal"));
  sp::sim::CameraRenderer cam(track);
  int weather_frames = 0;
  double render_s = 0.0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    cam.set_appearance(sp::sim::Appearance::draw(seed));
    for (int k = 0; k < 100; ++k) {
      for (int i = 0; i < 5; ++i) session.step(expert.drive(session.ground_truth(), 0.01));
      const auto t0 = Clock::now();
      const cv::Mat img = cam.render(session.world(), static_cast<std::uint64_t>(k));
      render_s += since(t0);
      weather_frames += img.empty() ? 0 : 1;
    }
  }
  std::printf("camera render 320x240       : %8.0f frames/s (%.2f ms/frame, 8 appearances)\n", weather_frames / render_s,
              1e3 * render_s / weather_frames);
  const Rate both = run(track, true, seconds);
  std::printf("physics + render every 5th  : %8.0f steps/s  (%.0f camera frames/s; target >= 2000 steps/s)\n", both.per_s,
              both.per_s / 5);
  return 0;
}
