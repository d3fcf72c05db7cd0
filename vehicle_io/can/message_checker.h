// Receive-side integrity checks for every frame, and the counts the supervisor's watchdogs read.
//
// For each watched message (sent by another node to `rx_node`, see the constructor) a frame is
// checked in this order, and the first failure is its verdict:
//   unknown id         id not in the DBC                         -> unknown_id count
//   malformed          dlc != DBC dlc, RTR / error frame, bad id -> malformed count
//   bad checksum       CHECKSUM signal != speedpilot_checksum()  -> per-message checksum_errors
//   bad counter        COUNTER != previous + 1 (mod 2^bits)      -> per-message counter_errors
// A frame that fails the checksum does not advance the counter; a bad counter re-synchronises
// to the received value (so one lost frame costs one error, not a stream of them). The first
// frame of a message, and the first after a timeout, only sets the counter.
// Timeouts come from the DBC cycle time: timeout_s = timeout_cycles * cycle, at least
// min_timeout_s; messages without a cycle time never time out. Time is always passed in.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "vehicle_io/can/can_frame.h"
#include "vehicle_io/can/dbc_database.h"

namespace sp::can {

struct MessageCheckerConfig {
  std::string counter_signal = "COUNTER";    ///< messages without it skip the counter check
  std::string checksum_signal = "CHECKSUM";  ///< 8 bits, byte aligned; absent = no check
  double timeout_cycles = 5.0;               ///< timeout = this many cycle times
  double min_timeout_s = 0.05;               ///< floor for fast messages
  void validate() const;                     ///< throws std::invalid_argument
};

enum class FrameVerdict { kOk, kIgnored, kUnknownId, kMalformed, kBadChecksum, kBadCounter };
[[nodiscard]] const char* to_string(FrameVerdict v);

/// Plain snapshot of one watched message (what the watchdogs read).
struct MessageHealth {
  std::string name;
  std::uint32_t id = 0;
  bool extended = false;
  double age_s = std::numeric_limits<double>::infinity();  ///< since the last good frame
  double timeout_s = std::numeric_limits<double>::infinity();
  bool timed_out = true;  ///< never received counts as timed out
  std::uint64_t received_ok = 0;
  std::uint64_t counter_errors = 0;
  std::uint64_t checksum_errors = 0;
  std::uint64_t malformed = 0;
};

struct BusHealth {
  std::vector<MessageHealth> messages;
  std::uint64_t unknown_id = 0;
  std::uint64_t malformed = 0;  ///< all malformed frames, watched or not
  std::uint64_t ignored = 0;    ///< known ids this node does not watch (e.g. its own tx)
  std::uint64_t total = 0;
  [[nodiscard]] const MessageHealth* find(const std::string& name) const;
  [[nodiscard]] bool any_timed_out() const;
  [[nodiscard]] std::uint64_t total_errors() const;  ///< counter + checksum + malformed + unknown
};

class MessageChecker {
 public:
  /// Watches every message with a signal received by `rx_node` and not sent by it. `db` must
  /// outlive the checker.
  /// An empty rx_node watches every message. Throws std::invalid_argument on a bad config.
  MessageChecker(const Database& db, const std::string& rx_node, MessageCheckerConfig config = {});

  FrameVerdict check(const CanFrame& frame, double now_s);
  [[nodiscard]] BusHealth snapshot(double now_s) const;

 private:
  struct Watched {
    const Message* message = nullptr;
    const Signal* counter = nullptr;
    const Signal* checksum = nullptr;
    double timeout_s = std::numeric_limits<double>::infinity();
    std::optional<double> last_ok_s;
    std::optional<std::uint64_t> last_counter;
    MessageHealth health;
  };
  [[nodiscard]] bool timed_out(const Watched& w, double now_s) const;

  const Database& db_;
  MessageCheckerConfig config_;
  std::map<std::uint64_t, Watched> watched_;
  std::uint64_t unknown_ = 0, malformed_ = 0, ignored_ = 0, total_ = 0;
};

}  // namespace sp::can
