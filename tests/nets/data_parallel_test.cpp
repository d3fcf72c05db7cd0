// Data-parallel training over c10d Gloo, with real processes (tests/nets/dist_worker.cpp) and
// a TCPStore on localhost:
//  - two ranks, each on half of every global batch, end with the weights of one process on the
//    whole batch (float tolerance), and equal to each other;
//  - a rank that dies, or stops answering, makes the other exit non-zero with a message within
//    the timeout (4 s), never a hang;
//  - train() as two ranks runs every phase; rank 0 alone writes the model, whose card records
//    the world size and the global batches;
//  - the sequence shards are disjoint and cover the set; the launcher variables are read and a
//    missing or bad one is named.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <netinet/in.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "nets/data_parallel.h"
#include "nets/synthetic_dataset.h"
#include "support/temp_dir.h"

extern char** environ;

namespace sp::nets {
namespace {

int free_port() {
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t len = sizeof a;
  if (::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &len) != 0)
    ADD_FAILURE() << "no free port";
  ::close(s);
  return ntohs(a.sin_port);
}

struct Proc {
  pid_t pid = -1;
  std::string log;
};

Proc spawn(const std::vector<std::string>& args, const std::string& log) {
  std::vector<char*> argv;
  std::vector<std::string> owned = args;
  owned.insert(owned.begin(), DIST_WORKER);
  for (auto& a : owned) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  Proc p;
  p.log = log;
  EXPECT_EQ(posix_spawn(&p.pid, DIST_WORKER, &fa, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&fa);
  return p;
}

/// Exit status, or -1 when it did not end within `limit_s` (then it is killed).
int wait_for(const Proc& p, double limit_s) {
  const auto t0 = std::chrono::steady_clock::now();
  for (;;) {
    int st = 0;
    if (::waitpid(p.pid, &st, WNOHANG) == p.pid) return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > limit_s) {
      ::kill(p.pid, SIGKILL);
      ::waitpid(p.pid, &st, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), {}};
}

std::vector<float> floats(const std::string& path) {
  const std::string b = slurp(path);
  std::vector<float> v(b.size() / sizeof(float));
  std::memcpy(v.data(), b.data(), v.size() * sizeof(float));
  return v;
}

class DataParallelTest : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const { return dir_.file(name); }
  sp::test::TempDir dir_{"sp_dp"};
};

TEST_F(DataParallelTest, TwoRanksOnHalfBatchesEndWithTheWeightsOfOneProcessOnTheWholeBatch) {
  const int steps = 6;
  const Proc one = spawn({"steps", "0", "1", "127.0.0.1", "0", std::to_string(steps), path("one.bin")}, path("one.log"));
  ASSERT_EQ(wait_for(one, 60), 0) << slurp(one.log);
  const std::string port = std::to_string(free_port());
  const Proc r0 = spawn({"steps", "0", "2", "127.0.0.1", port, std::to_string(steps), path("r0.bin")}, path("r0.log"));
  const Proc r1 = spawn({"steps", "1", "2", "127.0.0.1", port, std::to_string(steps), path("r1.bin")}, path("r1.log"));
  ASSERT_EQ(wait_for(r0, 60), 0) << slurp(r0.log);
  ASSERT_EQ(wait_for(r1, 60), 0) << slurp(r1.log);
  const std::vector<float> ref = floats(path("one.bin")), a = floats(path("r0.bin")), b = floats(path("r1.bin"));
  ASSERT_GT(ref.size(), 1000u);
  ASSERT_EQ(a.size(), ref.size());
  ASSERT_EQ(b.size(), ref.size());
  const Proc start = spawn({"steps", "0", "1", "127.0.0.1", "0", "0", path("start.bin")}, path("start.log"));
  ASSERT_EQ(wait_for(start, 60), 0) << slurp(start.log);
  const std::vector<float> init = floats(path("start.bin"));
  double max_diff = 0.0, max_moved = 0.0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    EXPECT_EQ(a[i], b[i]) << "the ranks' weights differ at " << i;
    max_diff = std::max(max_diff, static_cast<double>(std::abs(a[i] - ref[i])));
    max_moved = std::max(max_moved, static_cast<double>(std::abs(ref[i] - init[i])));
  }
  std::printf("max |w(2 ranks) - w(1 process)| = %.3g, max |w - w0| = %.3g over %zu weights\n", max_diff, max_moved, ref.size());
  EXPECT_LT(max_diff, 1e-5) << "two ranks vs one process";
  EXPECT_GT(max_moved, 1e-3) << "training moved the weights (else the comparison means nothing)";
}

TEST_F(DataParallelTest, ARankThatDiesEndsTheOtherWithAnErrorWithinTheTimeout) {
  for (const char* fault : {"--die-after", "--hang-after"}) {
    const std::string port = std::to_string(free_port());
    const Proc r0 = spawn({"steps", "0", "2", "127.0.0.1", port, "50", path("r0.bin"), fault, "3"}, path("r0.log"));
    const Proc r1 = spawn({"steps", "1", "2", "127.0.0.1", port, "50", path("r1.bin"), fault, "3"}, path("r1.log"));
    const auto t0 = std::chrono::steady_clock::now();
    const int rc = wait_for(r0, 30);
    const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ::kill(r1.pid, SIGKILL);
    (void)wait_for(r1, 5);
    EXPECT_EQ(rc, 1) << fault << ": " << slurp(r0.log);
    EXPECT_LT(took, 4.0 + 16.0) << fault << ": the 4 s timeout plus start-up and 3 steps on a loaded machine";
    const std::string log = slurp(r0.log);
    EXPECT_NE(log.find("train --dist: rank 0 of 2: gradient all-reduce failed (a rank died or stopped answering within 4 s)"),
              std::string::npos)
        << fault << ": " << log;
  }
}

TEST_F(DataParallelTest, TrainAsTwoRanksRunsEveryPhaseAndRankZeroAloneWritesTheModel) {
  sp::nets::testing::write_synthetic_speed_dataset(path("data"), 6, 40);
  const std::string port = std::to_string(free_port());
  const Proc r0 = spawn({"train", "0", "2", "127.0.0.1", port, path("data"), path("m")}, path("r0.log"));
  const Proc r1 = spawn({"train", "1", "2", "127.0.0.1", port, path("data"), path("m")}, path("r1.log"));
  ASSERT_EQ(wait_for(r0, 240), 0) << slurp(r0.log);
  ASSERT_EQ(wait_for(r1, 240), 0) << slurp(r1.log);
  const std::string log = slurp(r0.log);
  for (const char* phase : {"frames 2/2", "head 2/2", "e2e 1/1", "data parallel: 2 ranks"})
    EXPECT_NE(log.find(phase), std::string::npos) << phase << "\n" << log;
  EXPECT_EQ(slurp(r1.log).find("frames"), std::string::npos) << "rank 1 printed progress";
  const nlohmann::json card = nlohmann::json::parse(slurp(path("m.json")));
  EXPECT_EQ(card["training"]["world_size"], 2);
  EXPECT_EQ(card["training"]["global_frame_batch"], 8);
  EXPECT_EQ(card["training"]["global_batch"], 4);
  EXPECT_EQ(card["training"]["global_e2e_windows"], 4);
  EXPECT_EQ(card["training"]["phases"], "frames+head+e2e");
}

TEST(ShardSequences, ShardsOfAnEpochAreDisjointAndCoverEverySequence) {
  for (int world : {1, 2, 3, 7}) {
    for (std::uint64_t epoch : {1u, 2u, 1000u}) {
      std::multiset<std::size_t> seen;
      for (int r = 0; r < world; ++r) {
        const auto s = shard_sequences(20, 5, epoch, r, world);
        EXPECT_GE(s.size(), 20u / static_cast<std::size_t>(world));
        seen.insert(s.begin(), s.end());
      }
      ASSERT_EQ(seen.size(), 20u);
      for (std::size_t i = 0; i < 20; ++i) EXPECT_EQ(seen.count(i), 1u) << "world " << world << " epoch " << epoch;
    }
  }
  EXPECT_EQ(shard_sequences(4, 5, 1, 0, 1), (std::vector<std::size_t>{0, 1, 2, 3})) << "one rank reads in order";
  EXPECT_NE(shard_sequences(20, 5, 1, 0, 2), shard_sequences(20, 5, 2, 0, 2)) << "re-dealt per epoch";
  EXPECT_THROW(shard_sequences(2, 5, 1, 0, 3), std::invalid_argument);
}

TEST(DistFromEnv, ReadsTheLaunchersVariablesAndNamesAMissingOrBadOne) {
  const auto env = [](std::map<std::string, std::string> m) {
    return [m](const char* n) -> const char* {
      const auto it = m.find(n);
      return it == m.end() ? nullptr : it->second.c_str();
    };
  };
  const DistConfig t = dist_from_env(env({{"RANK", "1"}, {"WORLD_SIZE", "4"}, {"MASTER_ADDR", "node7"}, {"MASTER_PORT", "29400"}}), "", 60);
  EXPECT_EQ(t.rank, 1);
  EXPECT_EQ(t.world_size, 4);
  EXPECT_EQ(t.master_addr, "node7");
  EXPECT_EQ(t.master_port, 29400);
  EXPECT_FALSE(t.agent_store);
  EXPECT_TRUE(dist_from_env(env({{"RANK", "0"}, {"WORLD_SIZE", "2"}, {"MASTER_ADDR", "a"}, {"TORCHELASTIC_USE_AGENT_STORE", "True"}}),
                            "", 60).agent_store)
      << "under torchrun's static rendezvous its agent serves the store";
  const DistConfig s = dist_from_env(env({{"SLURM_PROCID", "2"}, {"SLURM_NTASKS", "3"}, {"MASTER_ADDR", "n1"}}), "", 60);
  EXPECT_EQ(s.rank, 2);
  EXPECT_EQ(s.world_size, 3);
  EXPECT_EQ(s.master_port, 29500);
  const DistConfig f = dist_from_env(env({{"RANK", "0"}, {"WORLD_SIZE", "2"}}), "/shared/store", 60);
  EXPECT_EQ(f.store_file, "/shared/store");
  const auto refused = [&](std::map<std::string, std::string> m, const std::string& needle) {
    try {
      (void)dist_from_env(env(m), "", 60);
      ADD_FAILURE() << "accepted; expected " << needle;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  refused({{"RANK", "0"}, {"MASTER_ADDR", "a"}}, "WORLD_SIZE or SLURM_NTASKS is not set");
  refused({{"RANK", "2"}, {"WORLD_SIZE", "2"}, {"MASTER_ADDR", "a"}}, "RANK='2' is not an integer in [0, 1]");
  refused({{"RANK", "0"}, {"WORLD_SIZE", "2x"}, {"MASTER_ADDR", "a"}}, "WORLD_SIZE='2x'");
  refused({{"RANK", "0"}, {"WORLD_SIZE", "2"}}, "MASTER_ADDR is not set");
  refused({{"RANK", "0"}, {"WORLD_SIZE", "2"}, {"MASTER_ADDR", "a"}, {"MASTER_PORT", "70000"}}, "MASTER_PORT='70000'");
}

TEST(DataParallelOneRank, EveryCallIsANoOp) {
  DataParallel dp(DistConfig{});
  auto p = torch::ones({3}, torch::requires_grad());
  (p * 2).sum().backward();
  const std::vector<double> x = dp.average_gradients({p}, {1.5, 2.0});
  EXPECT_EQ(x, (std::vector<double>{1.5, 2.0}));
  EXPECT_TRUE(torch::equal(p.grad(), torch::full({3}, 2.0)));
  EXPECT_TRUE(dp.broadcast_flag(true));
  EXPECT_EQ(dp.collectives(), 0u);
}

}  // namespace
}  // namespace sp::nets
