#include "nets/data_parallel.h"

#ifndef USE_C10D_GLOO  // the Torch CMake package defines it (Debian's libtorch is built with Gloo)
#define USE_C10D_GLOO
#endif
#include <torch/csrc/distributed/c10d/FileStore.hpp>
#include <torch/csrc/distributed/c10d/PrefixStore.hpp>
#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <functional>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <random>
#include <stdexcept>

#include "nets/dataset/seed_mix.h"

namespace sp::nets {

struct DataParallel::Group {
  c10::intrusive_ptr<c10d::Store> store;
  c10::intrusive_ptr<c10d::ProcessGroupGloo> pg;
};

namespace {

std::string where(const DistConfig& c) {
  return "train --dist: rank " + std::to_string(c.rank) + " of " + std::to_string(c.world_size);
}

/// c10's messages carry a backtrace after the first line.
std::string first_line(std::string msg) {
  if (const auto nl = msg.find('\n'); nl != std::string::npos) msg.resize(nl);
  return msg;
}

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", s);
  return buf;
}

}  // namespace

DistConfig dist_from_env(const std::function<const char*(const char*)>& env, const std::string& store_file,
                         double timeout_s) {
  const auto get = [&](std::initializer_list<const char*> names, const char*& used) -> const char* {
    for (const char* n : names) {
      if (const char* v = env(n); v != nullptr && *v != '\0') {
        used = n;
        return v;
      }
    }
    used = *names.begin();
    return nullptr;
  };
  const auto integer = [&](std::initializer_list<const char*> names, int lo, int hi, const char* fallback) {
    const char* used = nullptr;
    const char* v = get(names, used);
    std::string what;
    for (const char* n : names) what += (what.empty() ? "" : " or ") + std::string(n);
    if (v == nullptr) {
      if (fallback == nullptr) throw std::invalid_argument("train --dist: " + what + " is not set (the launcher sets it: torchrun, srun)");
      v = fallback;
    }
    char* end = nullptr;
    errno = 0;
    const long x = std::strtol(v, &end, 10);
    if (end == v || *end != '\0' || errno != 0 || x < lo || x > hi)
      throw std::invalid_argument("train --dist: " + std::string(used) + "='" + v + "' is not an integer in [" +
                                  std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return static_cast<int>(x);
  };
  DistConfig c;
  c.world_size = integer({"WORLD_SIZE", "SLURM_NTASKS"}, 1, 65536, nullptr);
  c.rank = integer({"RANK", "SLURM_PROCID"}, 0, c.world_size - 1, nullptr);
  c.store_file = store_file;
  if (store_file.empty()) {
    const char* used = nullptr;
    const char* addr = get({"MASTER_ADDR"}, used);
    if (addr == nullptr) throw std::invalid_argument("train --dist: MASTER_ADDR is not set (or give --dist-store FILE)");
    c.master_addr = addr;
    c.master_port = integer({"MASTER_PORT"}, 1, 65535, "29500");
    const char* used_agent = nullptr;
    const char* agent = get({"TORCHELASTIC_USE_AGENT_STORE"}, used_agent);
    c.agent_store = agent != nullptr && std::string(agent) == "True";
  }
  if (!(timeout_s > 0.0)) throw std::invalid_argument("train --dist-timeout must be > 0");
  c.timeout_s = timeout_s;
  return c;
}

DataParallel::DataParallel(const DistConfig& config) : config_(config) {
  if (config_.world_size < 1 || config_.rank < 0 || config_.rank >= config_.world_size)
    throw std::invalid_argument(where(config_) + ": rank must be in [0, world size)");
  if (config_.world_size == 1) return;
  const auto timeout = std::chrono::milliseconds(static_cast<std::int64_t>(config_.timeout_s * 1000.0));
  group_ = std::make_unique<Group>();
  try {
    if (!config_.store_file.empty()) {
      group_->store = c10::make_intrusive<c10d::FileStore>(config_.store_file, config_.world_size);
    } else {
      c10d::TCPStoreOptions o;
      o.port = static_cast<std::uint16_t>(config_.master_port);
      o.isServer = config_.rank == 0 && !config_.agent_store;
      o.numWorkers = static_cast<std::size_t>(config_.world_size);
      o.timeout = timeout;
      group_->store = c10::make_intrusive<c10d::TCPStore>(config_.master_addr, o);
    }
    group_->store->setTimeout(timeout);
    auto opts = c10d::ProcessGroupGloo::Options::create(timeout);
    // The interface this host reaches the others on: the address MASTER_ADDR resolves from here
    // is not it on other hosts, so let Gloo pick the hostname's (loopback for a one-host run).
    const bool local = config_.store_file.empty() && (config_.master_addr == "127.0.0.1" || config_.master_addr == "localhost");
    opts->devices.push_back(local ? c10d::ProcessGroupGloo::createDeviceForHostname("127.0.0.1")
                                  : c10d::ProcessGroupGloo::createDefaultDevice());
    opts->threads = 1;  // one collective at a time; the compute threads are torch's
    group_->pg = c10::make_intrusive<c10d::ProcessGroupGloo>(
        c10::make_intrusive<c10d::PrefixStore>("speedpilot", group_->store), config_.rank, config_.world_size, opts);
  } catch (const std::exception& e) {
    throw std::runtime_error(where(config_) + ": cannot form the process group within " + seconds(config_.timeout_s) +
                             " s (are all ranks started, with the same MASTER_ADDR:MASTER_PORT or --dist-store?): " +
                             first_line(e.what()));
  }
}

DataParallel::~DataParallel() = default;

void DataParallel::run(std::vector<torch::Tensor>& tensors, bool broadcast, const char* what) {
  Stats& stats = broadcast ? broadcasts_ : gradients_;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    if (broadcast) {
      c10d::BroadcastOptions o;
      o.rootRank = 0;
      group_->pg->broadcast(tensors, o)->wait();
    } else {
      group_->pg->allreduce(tensors)->wait();
    }
  } catch (const std::exception& e) {
    throw std::runtime_error(where(config_) + ": " + what + " failed (a rank died or stopped answering within " +
                             seconds(config_.timeout_s) + " s): " + first_line(e.what()));
  }
  stats.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++stats.buckets;
  for (const torch::Tensor& t : tensors) stats.bytes += static_cast<double>(t.numel() * t.element_size());
}

double DataParallel::seconds_since_start() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void DataParallel::broadcast(const std::vector<torch::Tensor>& params) {
  if (!group_) return;
  torch::NoGradGuard no_grad;
  for (const torch::Tensor& p : params) {
    std::vector<torch::Tensor> t{p.detach()};  // shares p's storage: broadcast writes in place
    if (!t[0].is_contiguous()) throw std::invalid_argument(where(config_) + ": broadcast of a non-contiguous tensor");
    run(t, true, "parameter broadcast");
  }
  ++broadcasts_.calls;
}

std::vector<double> DataParallel::average_gradients(const std::vector<torch::Tensor>& params, std::vector<double> extras) {
  if (!group_) return extras;
  ++gradients_.calls;
  torch::NoGradGuard no_grad;
  std::vector<torch::Tensor> grads;
  for (const torch::Tensor& p : params) {
    if (!p.requires_grad()) continue;
    if (!p.grad().defined()) p.mutable_grad() = torch::zeros_like(p);  // unused this step: its gradient is 0
    grads.push_back(p.grad());
  }
  const double inv = 1.0 / static_cast<double>(config_.world_size);
  const std::size_t per_bucket = kBucketBytes / sizeof(float);
  std::size_t i = 0;
  do {
    const std::size_t first = i;  // this bucket: grads[first, i)
    std::size_t n = 0;
    while (i < grads.size() && (i == first || n + static_cast<std::size_t>(grads[i].numel()) <= per_bucket))
      n += static_cast<std::size_t>(grads[i++].numel());
    const bool carry = i == grads.size() && !extras.empty();  // the extras ride in the last bucket
    std::vector<torch::Tensor> parts;
    for (std::size_t g = first; g < i; ++g) parts.push_back(grads[g].reshape({-1}));
    std::vector<float> x(extras.begin(), extras.end());
    if (carry) parts.push_back(torch::from_blob(x.data(), {static_cast<int64_t>(x.size())}, torch::kFloat32));
    if (parts.empty()) break;
    std::vector<torch::Tensor> flat{torch::cat(parts)};
    run(flat, false, "gradient all-reduce");
    std::int64_t at = 0;
    for (std::size_t g = first; g < i; ++g) {
      const std::int64_t len = grads[g].numel();
      grads[g].copy_(flat[0].narrow(0, at, len).view_as(grads[g]).mul(inv));
      at += len;
    }
    if (carry) {
      auto tail = flat[0].narrow(0, at, static_cast<std::int64_t>(extras.size()));
      for (std::size_t k = 0; k < extras.size(); ++k) extras[k] = tail[static_cast<std::int64_t>(k)].item<double>();
    }
  } while (i < grads.size());
  return extras;
}

bool DataParallel::broadcast_flag(bool flag) {
  if (!group_) return flag;
  std::vector<torch::Tensor> t{torch::full({1}, flag ? 1.0F : 0.0F)};
  run(t, true, "decision broadcast");
  ++broadcasts_.calls;
  return t[0].item<float>() > 0.5F;
}

std::vector<std::size_t> shard_sequences(std::size_t n, std::uint64_t seed, std::uint64_t epoch, int rank, int world) {
  if (world < 1 || rank < 0 || rank >= world) throw std::invalid_argument("shard_sequences: rank outside [0, world)");
  if (n < static_cast<std::size_t>(world))
    throw std::invalid_argument("train --dist: " + std::to_string(n) + " training sequences for " + std::to_string(world) +
                                " ranks: every rank needs at least one");
  std::vector<std::size_t> all(n);
  std::iota(all.begin(), all.end(), std::size_t{0});
  if (world == 1) return all;
  std::mt19937_64 rng(data::mix3(seed, 0x5AA4D000ull, epoch));
  std::shuffle(all.begin(), all.end(), rng);
  std::vector<std::size_t> mine;
  for (std::size_t k = static_cast<std::size_t>(rank); k < n; k += static_cast<std::size_t>(world)) mine.push_back(all[k]);
  return mine;
}

}  // namespace sp::nets
