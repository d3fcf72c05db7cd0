// Ctrl-C for the long commands (record, train): the first SIGINT only raises a flag that their
// loops poll (RecordOptions / TrainConfig::should_stop), so they finish the unit of work they
// are in, keep everything written so far valid and print their summary; a second SIGINT
// kills the process at once (the default action is restored by the first).
//
// Contract: install_sigint_stop() may be called once per command; stop_requested() is
// async-signal-safe to set and cheap to poll.
#pragma once

#include <atomic>
#include <csignal>

namespace sp::app {

inline std::atomic<bool>& sigint_flag() {
  static std::atomic<bool> flag{false};
  return flag;
}

extern "C" inline void sp_on_sigint(int) {
  sigint_flag().store(true, std::memory_order_relaxed);
  std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C ends the process
}

inline void install_sigint_stop() {
  static_assert(std::atomic<bool>::is_always_lock_free, "the flag is set from a signal handler");
  sigint_flag().store(false);
  std::signal(SIGINT, sp_on_sigint);
}

[[nodiscard]] inline bool stop_requested() { return sigint_flag().load(std::memory_order_relaxed); }

}  // namespace sp::app
