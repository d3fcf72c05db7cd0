// One rank of the data-parallel tests (tests/nets/data_parallel_test.cpp starts several):
//
//   dist_worker steps RANK WORLD ADDR PORT STEPS OUT [--die-after K | --hang-after K]
//     a tiny vanilla net, Adam, STEPS steps of train_step on a synthetic global batch of 8
//     frames per step (the same on every rank, seeded by the step); this rank takes rows
//     [RANK * 8 / WORLD, (RANK + 1) * 8 / WORLD) and averages its gradients with the others'
//     (DataParallel over a TCPStore at ADDR:PORT, rank 0 serving it); the final parameters go to
//     OUT as raw float32. WORLD 1 is the one-process reference on the whole batch. --die-after K:
//     rank 1 exits (status 3) after K steps; --hang-after K: rank 1 stops answering (sleeps).
//   dist_worker train RANK WORLD ADDR PORT DATA OUT
//     nets::train() of a small lstm_lp run (every phase) as rank RANK of WORLD.
//
// Exit status 0, or 1 with the error on stderr.
#include <torch/torch.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>
#include <unistd.h>

#include "nets/data_parallel.h"
#include "nets/net_factory.h"
#include "nets/tiny_spec.h"
#include "nets/train_step.h"
#include "nets/trainer.h"

namespace {

using namespace sp::nets;

constexpr int kGlobalBatch = 8;

int steps(const DistConfig& dist, int n, const std::string& out, const std::string& fault, int fault_step) {
  torch::set_num_threads(1);
  torch::manual_seed(3);
  DataParallel dp(dist);
  Net net(sp::nets::testing::tiny_spec(Arch::kVanilla), 0.4F);
  torch::optim::Adam opt(net.module()->parameters(), torch::optim::AdamOptions(1e-2));
  const std::vector<torch::Tensor> params = net.module()->parameters();
  dp.broadcast(params);
  const int per_rank = kGlobalBatch / dist.world_size;
  for (int step = 0; step < n; ++step) {
    if (dist.rank == 1 && step == fault_step) {
      if (fault == "--die-after") _exit(3);
      if (fault == "--hang-after") std::this_thread::sleep_for(std::chrono::hours(1));
    }
    torch::manual_seed(100 + static_cast<std::uint64_t>(step));  // the step's global batch
    const auto x = torch::rand({kGlobalBatch, 1, 3, 24, 30});
    const auto y = x.mean({1, 2, 3, 4}).unsqueeze(1) * 2.0;
    LstmState none;
    train_step(net, opt, x.narrow(0, dist.rank * per_rank, per_rank), y.narrow(0, dist.rank * per_rank, per_rank), none,
               {0.0, 1e-4}, {}, [&](StepResult&) {
                 dp.average_gradients(params);
                 return true;
               });
  }
  std::ofstream f(out, std::ios::binary);
  for (const auto& p : params) {
    const auto c = p.detach().contiguous();
    f.write(reinterpret_cast<const char*>(c.data_ptr<float>()), static_cast<std::streamsize>(c.numel() * sizeof(float)));
  }
  return f ? 0 : 1;
}

int train_run(const DistConfig& dist, const std::string& data, const std::string& out) {
  TrainConfig c;
  c.data_dirs = {data};
  c.arch = "lstm_lp";
  c.out = out;
  c.epochs = 2, c.frame_batch = 4, c.max_steps_per_epoch = 3, c.threads = 1, c.val_fraction = 0.2;
  c.head_steps = 4, c.head_rounds = 2, c.window = 8, c.burn_in = 8, c.batch = 2;
  c.e2e_steps = 2, c.e2e_rounds = 1, c.e2e_window = 4, c.e2e_burn_in = 4, c.e2e_batch = 2, c.e2e_accum = 1;
  c.dist = dist;
  const TrainReport r = train(c, std::cerr);
  std::printf("rank %d: %zu epochs, best %.4f\n", dist.rank, r.epochs.size(), r.best_val_mae);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 8) throw std::invalid_argument("usage: dist_worker steps|train RANK WORLD ADDR PORT ...");
    const std::string mode = argv[1];
    DistConfig dist;
    dist.rank = std::stoi(argv[2]);
    dist.world_size = std::stoi(argv[3]);
    dist.master_addr = argv[4];
    dist.master_port = std::stoi(argv[5]);
    dist.timeout_s = 4.0;  // the tests' bound on noticing a lost rank
    if (mode == "steps")
      return steps(dist, std::stoi(argv[6]), argv[7], argc > 9 ? argv[8] : "", argc > 9 ? std::stoi(argv[9]) : -1);
    if (mode == "train" && argc >= 8) return train_run(dist, argv[6], argv[7]);
    throw std::invalid_argument("unknown mode " + mode);
  } catch (const std::exception& e) {
    std::cerr << "dist_worker: " << e.what() << "\n";
    return 1;
  }
}
