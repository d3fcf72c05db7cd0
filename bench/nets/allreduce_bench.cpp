// The gradient all-reduce of data-parallel training alone (nets/data_parallel.h): SpeedNet's
// gradients (default lstm_lp shapes) averaged over WORLD ranks, back to back, so the time is the
// communication's and not a slower rank's compute. bench/nets/scaling.sh starts the ranks:
//   allreduce_bench --rank R --world N --port P [--iters 200] [--arch lstm_lp]
// Rank 0 prints one JSON line: parameters, bytes, buckets, mean / p50 / p90 ms per all-reduce.
#include <CLI/CLI.hpp>
#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "nets/data_parallel.h"
#include "nets/net_factory.h"

int main(int argc, char** argv) {
  using namespace sp::nets;
  CLI::App app{"Gradient all-reduce time of data-parallel training"};
  DistConfig dist;
  int iters = 200;
  std::string arch = "lstm_lp";
  app.add_option("--rank", dist.rank)->required();
  app.add_option("--world", dist.world_size)->required();
  app.add_option("--addr", dist.master_addr)->capture_default_str();
  app.add_option("--port", dist.master_port)->required();
  app.add_option("--iters", iters)->capture_default_str();
  app.add_option("--arch", arch)->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  torch::set_num_threads(1);
  dist.timeout_s = 60;
  DataParallel dp(dist);
  Net net(default_spec(arch_from_string(arch)), 0.3F);
  const std::vector<torch::Tensor> params = net.module()->parameters();
  for (const auto& p : params) p.mutable_grad() = torch::randn_like(p);
  for (int i = 0; i < 10; ++i) dp.average_gradients(params, {1.0});  // warm-up: connections, buffers
  std::vector<double> ms;
  for (int i = 0; i < iters; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    dp.average_gradients(params, {1.0});
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  double mean = 0.0;
  for (double x : ms) mean += x / static_cast<double>(ms.size());
  const DataParallel::Stats& s = dp.gradient_stats();
  if (dp.root())
    std::printf("{\"arch\":\"%s\",\"world\":%d,\"parameters\":%lld,\"mb\":%.3f,\"buckets\":%llu,\"mean_ms\":%.3f,"
                "\"p50_ms\":%.3f,\"p90_ms\":%.3f}\n",
                arch.c_str(), dp.world(), static_cast<long long>(net.parameter_count()), s.bytes / 1e6 / static_cast<double>(s.calls),
                static_cast<unsigned long long>(s.buckets / s.calls), mean, ms[ms.size() / 2], ms[ms.size() * 9 / 10]);
  return 0;
}
