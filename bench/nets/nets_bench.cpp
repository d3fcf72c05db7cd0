// Benchmarks of the networks on this machine's CPU (numbers go to docs/results.md and
// bench/README.md, never into unit tests):
//   inference  batch 1, streaming (LSTM state carried): SpeedNet, LateralNet and both, p50/p99
//   training   train_step of SpeedNet on a [batch, window] input: frames/s. Default: vanilla on
//              [32, 1], the frame-phase step of the trainer; --train-arch lstm_lp --batch 8
//              --window 16 gives a plain window step;
//   e2e        the end-to-end phase's step (nets/phase_e2e.h, the same functions): e2e_accum
//              micro-batches of e2e_batch windows, each a gradient-free burn-in of e2e_burn_in
//              frames then e2e_window frames with gradient, one Adam step; frames/s counts the
//              window frames (the burn-in's cost is inside the time). --e2e-steps 0 skips it.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "nets/net_factory.h"
#include "nets/phase_e2e.h"
#include "nets/train_step.h"
#include "nets/allocator.h"

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

sp::nets::LossWeights w5() { return {5.0, 1e-6}; }  // lstm_lp: lambda_p 5, lambda_reg 1e-6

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
  int e2e_steps = 10, e2e_window = 8, e2e_burn_in = 24, e2e_batch = 4, e2e_accum = 2;
  app.add_option("--threads", threads)->capture_default_str();
  app.add_option("--iters", iters, "Inference iterations")->capture_default_str();
  app.add_option("--steps", steps, "Timed training steps")->capture_default_str();
  app.add_option("--batch", batch)->capture_default_str();
  app.add_option("--window", window)->capture_default_str();
  app.add_option("--train-arch", train_arch, "vanilla | lstm | lstm_lp")->capture_default_str();
  app.add_option("--e2e-steps", e2e_steps, "Timed end-to-end steps (0: skip)")->capture_default_str();
  app.add_option("--e2e-window", e2e_window)->capture_default_str();
  app.add_option("--e2e-burn-in", e2e_burn_in)->capture_default_str();
  app.add_option("--e2e-batch", e2e_batch)->capture_default_str();
  app.add_option("--e2e-accum", e2e_accum)->capture_default_str();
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
  const double train_fps = steps * batch * window / s;
  double e2e_fps = 0.0;
  if (e2e_steps > 0) {
    Net e2e(default_spec(Arch::kLstmLp));
    torch::optim::Adam eopt(e2e.module()->parameters(), torch::optim::AdamOptions(1e-4));
    auto burn = torch::randn({e2e_batch * e2e_burn_in, 3, 240, 300});
    auto ex = torch::randn({e2e_batch, e2e_window, 3, 240, 300});
    auto ey = torch::rand({e2e_batch, e2e_window});
    const std::vector<int64_t> counts(static_cast<std::size_t>(e2e_batch), e2e_burn_in);
    auto step = [&] {
      e2e.module()->train();
      eopt.zero_grad();
      for (int a = 0; a < e2e_accum; ++a) {
        const LstmState st = burn_in_state(e2e.speed(), burn, counts);
        (void)e2e_backward(e2e, ex, ey, st, w5(), e2e_accum);
      }
      eopt.step();
    };
    step();  // warm-up
    auto te = Clock::now();
    for (int i = 0; i < e2e_steps; ++i) step();
    const double es = ms_since(te) / 1000.0;
    e2e_fps = static_cast<double>(e2e_steps) * e2e_batch * e2e_window * e2e_accum / es;
    std::printf("e2e training (lstm_lp, %d x %d windows of %d frames after a %d-frame burn-in, %d steps): %.1f frames/s "
                "(%.1f ms/step)\n",
                e2e_accum, e2e_batch, e2e_window, e2e_burn_in, e2e_steps, e2e_fps, 1000.0 * es / e2e_steps);
  }
  std::printf("{\"speednet_p50_ms\":%.3f,\"speednet_p99_ms\":%.3f,\"both_p50_ms\":%.3f,\"both_p99_ms\":%.3f,"
              "\"train_frames_per_s\":%.1f,\"e2e_frames_per_s\":%.1f}\n",
              pct(t_speed, 0.5), pct(t_speed, 0.99), pct(t_both, 0.5), pct(t_both, 0.99), train_fps, e2e_fps);
  return 0;
}
