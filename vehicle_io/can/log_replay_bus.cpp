#include "vehicle_io/can/log_replay_bus.h"

namespace sp::can {

LogReplayBus::LogReplayBus(std::istream& log, std::string source, const Clock& clock, CandumpWriter* tx_log,
                           std::string interface)
    : log_(log), source_(std::move(source)), clock_(clock), tx_log_(tx_log), interface_(std::move(interface)) {
  read_next();
}

void LogReplayBus::read_next() {
  pending_.reset();
  std::string line;
  while (!eof_ && std::getline(log_, line)) {
    ++line_;
    if (line.empty() || line[0] == '#') continue;
    std::string error;
    if (auto e = parse_candump_line(line, error)) {
      if (!have_t0_) {
        t0_us_ = e->stamp_us;
        have_t0_ = true;
      }
      pending_ = std::move(e);
      return;
    }
    if (bad_lines_++ == 0) first_error_ = source_ + ":" + std::to_string(line_) + ": " + error;
  }
  eof_ = true;
}

std::optional<CanFrame> LogReplayBus::receive() {
  if (!pending_) return std::nullopt;
  const std::int64_t now_us = stamp_to_us(clock_.now_s());
  if (pending_->stamp_us - t0_us_ > now_us) return std::nullopt;
  CanFrame f = pending_->frame;
  ++stats_.received;
  read_next();
  return f;
}

bool LogReplayBus::send(const CanFrame& frame) {
  ++stats_.sent;
  if (tx_log_ != nullptr) tx_log_->write(clock_.now_s(), interface_, frame);
  return true;
}

}  // namespace sp::can
