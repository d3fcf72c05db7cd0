// Loop latency of the one runtime, per camera tick: render + both policies + supervisor +
// controllers + physics (the tick that carries a new frame), and per physics tick in between,
// with the simulated car in-process or behind the CAN link.
//
//   ./build/bin/loop_latency [--policy net|oracle] [--seconds 60] [--camera forward|chase] [--over-can]
//
// Wall-clock timing is the point of a benchmark; the simulated path itself reads no clock.
// Prints p50 / p99 / max in ms and the real-time factor.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "runtime/sim/sim_run.h"
#include "nets/allocator.h"

namespace {

double pct(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  const auto i = static_cast<std::size_t>(p / 100.0 * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(i), v.end());
  return v[i];
}

}  // namespace

int main(int argc, char** argv) {
  sp::nets::tune_allocator_for_tensors();  // see nets/allocator.h
  CLI::App cli{"Closed-loop stack latency per camera tick"};
  std::string policy = "net", camera = "forward";
  double seconds = 60.0;
  bool over_can = false;
  cli.add_option("--policy", policy, "net or oracle")->capture_default_str();
  cli.add_option("--camera", camera, "forward or chase")->capture_default_str();
  cli.add_option("--seconds", seconds, "Simulated seconds")->capture_default_str();
  cli.add_flag("--over-can", over_can, "The simulated car behind the CAN link (virtual bus)");
  CLI11_PARSE(cli, argc, argv);

  const sp::sim::Track track = sp::sim::Track::load("assets/tracks/test_track.yaml");
  sp::rt::SimRunOptions opt;
  opt.policy = policy;
  opt.camera = camera;
  opt.over_can = over_can;
  opt.car.op.expert_longitudinal = true;
  opt.car.op.engage_at_s = 1.0;
  sp::rt::SimRun stack(track, opt);
  std::vector<double> camera_ms, other_ms;
  const auto t_start = std::chrono::steady_clock::now();
  while (stack.session().clock().now_s() < seconds) {
    const auto t0 = std::chrono::steady_clock::now();
    const bool new_frame = stack.tick().new_frame;
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    (new_frame ? camera_ms : other_ms).push_back(ms);
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  std::printf("loop latency, policy %s (%s / %s), camera %s, %s, %.0f s simulated\n", policy.c_str(),
              stack.loop().speed_policy().name(), policy == "net" ? "nets" : "privileged expert, no networks",
              camera.c_str(), over_can ? "over CAN" : "direct", seconds);
  std::printf("  camera tick (render + policies + supervisor + control + physics): p50 %.2f ms  p99 %.2f ms  max %.2f ms  (%zu ticks)\n",
              pct(camera_ms, 50), pct(camera_ms, 99), pct(camera_ms, 100), camera_ms.size());
  std::printf("  other physics ticks (supervisor + control + physics):             p50 %.3f ms  p99 %.3f ms\n",
              pct(other_ms, 50), pct(other_ms, 99));
  std::printf("  real-time factor: %.1fx\n", seconds / wall_s);
  return 0;
}
