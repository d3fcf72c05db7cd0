// Benchmarks of the networks on this machine's CPU (numbers go to docs/results.md and
// bench/README.md, never into unit tests):
//   inference  batch 1, streaming (LSTM state carried): SpeedNet, LateralNet and both, p50/p99
//   training   train_step of SpeedNet on a [batch, window] input: frames/s. Default: vanilla on
//              [32, 1], the frame-phase step of the trainer; --train-arch lstm_lp --batch 8
//              --window 16 gives an end-to-end window step.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "nets/net_factory.h"
#include "nets/train_step.h"
#include "nets/allocator.h"

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

double pct(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))];
}

}  // namespace

int main(int argc, char** argv) {
  sp::nets::tune_allocator_for_tensors();  // see nets/allocator.h
  CLI::App app{"SpeedNet / LateralNet inference latency and training throughput"};
  int threads = 2, iters = 300, steps = 30, batch = 32, window = 1;
  std::string train_arch = "vanilla";
  app.add_option("--threads", threads)->capture_default_str();
  app.add_option("--iters", iters, "Inference iterations")->capture_default_str();
  app.add_option("--steps", steps, "Timed training steps")->capture_default_str();
  app.add_option("--batch", batch)->capture_default_str();
  app.add_option("--window", window)->capture_default_str();
  app.add_option("--train-arch", train_arch, "vanilla | lstm | lstm_lp")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  using namespace sp::nets;
  torch::set_num_threads(threads);
  torch::manual_seed(0);

  Net speed(default_spec(Arch::kLstmLp)), lateral(default_spec(Arch::kLateral));
  speed.module()->eval();
  lateral.module()->eval();
  auto frame = torch::randn({1, 1, 3, 240, 300});
  std::vector<double> t_speed, t_lat, t_both;
  {
    torch::NoGradGuard no_grad;
    LstmState state;
    for (int i = 0; i < iters + 20; ++i) {
      auto t0 = Clock::now();
      auto [y, next] = speed.forward(frame, state);
      state = next;
      (void)y.item<float>();
      const double a = ms_since(t0);
      auto t1 = Clock::now();
      (void)lateral.forward(frame).first.item<float>();
      const double b = ms_since(t1);
      if (i >= 20) t_speed.push_back(a), t_lat.push_back(b), t_both.push_back(a + b);
    }
  }
  std::printf("threads %d, batch-1 inference over %d frames (ms):\n", threads, iters);
  std::printf("  %-18s p50 %6.2f  p99 %6.2f\n", "SpeedNet", pct(t_speed, 0.5), pct(t_speed, 0.99));
  std::printf("  %-18s p50 %6.2f  p99 %6.2f\n", "LateralNet", pct(t_lat, 0.5), pct(t_lat, 0.99));
  std::printf("  %-18s p50 %6.2f  p99 %6.2f\n", "both", pct(t_both, 0.5), pct(t_both, 0.99));

  Net trained(default_spec(arch_from_string(train_arch)));
  torch::optim::Adam opt(trained.module()->parameters(), torch::optim::AdamOptions(1e-3));
  auto x = torch::randn({batch, window, 3, 240, 300});
  auto y = torch::rand({batch, window});
  LstmState state;
  const LossWeights w{train_arch == "lstm_lp" ? 5.0 : 0.0, 1e-6};
  train_step(trained, opt, x, y, state, w);  // warm-up
  auto t0 = Clock::now();
  for (int i = 0; i < steps; ++i) train_step(trained, opt, x, y, state, w);
  const double s = ms_since(t0) / 1000.0;
  std::printf("training (%s, batch %d x window %d, %d steps): %.0f frames/s (%.1f ms/step)\n", train_arch.c_str(), batch, window, steps,
              steps * batch * window / s, 1000.0 * s / steps);
  std::printf("{\"speednet_p50_ms\":%.3f,\"speednet_p99_ms\":%.3f,\"both_p50_ms\":%.3f,\"both_p99_ms\":%.3f,"
              "\"train_frames_per_s\":%.1f}\n",
              pct(t_speed, 0.5), pct(t_speed, 0.99), pct(t_both, 0.5), pct(t_both, 0.99), steps * batch * window / s);
  return 0;
}
