#include "app/faults/expert_perception.h"

#include <stdexcept>

namespace sp::app {
namespace {

/// SplitMix64 finaliser: a stable per-frame "content hash".
std::uint64_t frame_hash(std::uint64_t sequence) {
  std::uint64_t z = sequence * 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace

std::string PerceptionConfig::validate() const {
  if (frame_period_ticks < 1) return "frame_period_ticks must be >= 1";
  if (latency_ticks < 0) return "latency_ticks must be >= 0";
  return "";
}

ExpertPerception::ExpertPerception(PerceptionConfig config) : config_(config) {
  if (const std::string e = config_.validate(); !e.empty())
    throw std::invalid_argument("PerceptionConfig: " + e);
}

const PerceptionSample& ExpertPerception::step(double t_s, double expert_target_mps,
                                               double expert_curvature_1pm) {
  const auto period = static_cast<std::uint64_t>(config_.frame_period_ticks);
  if (tick_ % period == 0) {
    sup::FrameMeta& f = sample_.frame;
    ++f.sequence;
    f.stamp_s = t_s;
    f.content_hash = frame_hash(f.sequence);
    pending_.push_back({tick_ + static_cast<std::uint64_t>(config_.latency_ticks),
                        {expert_target_mps, t_s, expert_curvature_1pm, t_s}});
  }
  while (!pending_.empty() && pending_.front().publish_tick <= tick_) {
    sample_.nets = pending_.front().nets;
    pending_.pop_front();
  }
  ++tick_;
  return sample_;
}

}  // namespace sp::app
