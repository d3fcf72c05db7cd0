// Data-parallel training over PyTorch's c10d: a Gloo process group (the engine PyTorch's own
// DistributedDataParallel uses on CPU) rendezvoused through a TCPStore (rank 0 serves it at
// MASTER_ADDR:MASTER_PORT) or a FileStore on a shared file system. Internal to nets/ (torch).
//
//   broadcast(params)            rank 0's values to every rank (the start of each phase)
//   average_gradients(params, x) the gradients of `params` summed over the ranks and divided by
//                                the world size, in buckets of at most kBucketBytes (one
//                                flattened all-reduce per bucket, in parameter order, as DDP's
//                                reducer does); `x` (a few doubles: the step's loss, a stop
//                                flag) rides in the last bucket and comes back summed
//   broadcast_flag(b)            rank 0's decision (early stop) to every rank
//   shard_sequences(...)         which training sequences a rank reads (torch-free, below)
//
// Contract: with world_size 1 there is no group and every call returns at once (the gradients
// untouched, `x` as given). Construction throws std::invalid_argument for a bad config and
// std::runtime_error when the group cannot form within timeout_s. A collective whose peer died
// or did not answer within timeout_s throws std::runtime_error "train --dist: rank R of N: ...
// (a rank died or stopped answering)" — never a hang. Every rank must make the same calls in
// the same order with the same shapes (all phases do: same code, same step counts).
#pragma once

#include <torch/torch.h>

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "nets/trainer.h"

namespace sp::nets {

class DataParallel {
 public:
  static constexpr std::size_t kBucketBytes = 4u << 20;  ///< 1 M floats

  explicit DataParallel(const DistConfig& config);
  ~DataParallel();
  DataParallel(const DataParallel&) = delete;
  DataParallel& operator=(const DataParallel&) = delete;

  [[nodiscard]] int rank() const { return config_.rank; }
  [[nodiscard]] int world() const { return config_.world_size; }
  [[nodiscard]] bool root() const { return config_.rank == 0; }
  [[nodiscard]] bool enabled() const { return config_.world_size > 1; }

  void broadcast(const std::vector<torch::Tensor>& params);
  std::vector<double> average_gradients(const std::vector<torch::Tensor>& params, std::vector<double> extras = {});
  bool broadcast_flag(bool flag);

  /// What the collectives cost (the benchmark's all-reduce figure): one gradient all-reduce is
  /// one average_gradients() call, all its buckets.
  struct Stats {
    std::uint64_t calls = 0, buckets = 0;
    double bytes = 0.0, seconds = 0.0;
  };
  [[nodiscard]] const Stats& gradient_stats() const { return gradients_; }
  [[nodiscard]] const Stats& broadcast_stats() const { return broadcasts_; }
  [[nodiscard]] std::uint64_t collectives() const { return gradients_.buckets + broadcasts_.buckets; }
  [[nodiscard]] double seconds_since_start() const;

 private:
  struct Group;
  void run(std::vector<torch::Tensor>& tensors, bool broadcast, const char* what);

  DistConfig config_;
  std::unique_ptr<Group> group_;
  Stats gradients_, broadcasts_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

/// The training sequences rank `rank` of `world` reads in draw `epoch`: all of them in order when
/// world is 1; else a shuffle seeded by (seed, epoch), dealt round robin, so the ranks' shards are
/// disjoint and cover every sequence. Throws std::invalid_argument when n < world.
std::vector<std::size_t> shard_sequences(std::size_t n, std::uint64_t seed, std::uint64_t epoch, int rank, int world);

}  // namespace sp::nets
