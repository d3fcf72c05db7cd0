// libFuzzer target: arbitrary frames against speedpilot.dbc.
// Input layout: a stream of 14-byte records (4 id, 1 flags, 1 dlc, 8 data) fed to the
// MessageChecker, the generic decoder and the typed decoders; then the whole input as candump
// log text through the log reader and decode_log. Nothing may crash; malformed frames must
// only be counted.
#include <cstddef>
#include <cstdint>
#include <sstream>

#include "vehicle_io/can/candump_log.h"
#include "vehicle_io/can/dbc_load.h"
#include "vehicle_io/can/dbc_text.h"
#include "vehicle_io/can/message_checker.h"
#include "vehicle_io/can/speedpilot_messages.h"

namespace {

const sp::can::Database& speedpilot_db() {
  static const sp::can::Database db =
      sp::can::load_dbc_file(SPEEDPILOT_SOURCE_DIR "/assets/can/speedpilot.dbc", {.strict = true});
  return db;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const sp::can::Database& db = speedpilot_db();
  static const sp::can::SpeedpilotCodec codec(db);
  sp::can::MessageChecker checker(db, sp::can::kAppNode);
  double t = 0.0;
  for (std::size_t off = 0; off + 14 <= size; off += 14, t += 0.01) {
    sp::can::CanFrame f;
    f.id = static_cast<std::uint32_t>(data[off] | data[off + 1] << 8 | data[off + 2] << 16 |
                                      data[off + 3] << 24);
    const std::uint8_t flags = data[off + 4];
    if (flags & 0x80) f.id &= 0x7FF;  // bias toward real ids
    f.extended = flags & 1;
    f.rtr = flags & 2;
    f.error_frame = flags & 4;
    f.fd = flags & 8;  // FD frames: payload up to 64 bytes, the rest stays zero
    f.dlc = data[off + 5];  // may be > 8: must be refused, not read past the array
    for (int i = 0; i < 8; ++i)
      f.data[static_cast<std::size_t>(i)] = data[off + 6 + static_cast<std::size_t>(i)];
    (void)checker.check(f, t);
    if (const auto* m = db.find(f.id & 0x1FFFFFFF, f.extended))
      (void)sp::can::decode_message(*m, f);
    (void)codec.decode_vehicle_speed(f);
    (void)codec.decode_driver_input(f);
    (void)codec.decode_accel_request(f);
  }
  (void)checker.snapshot(t);
  std::istringstream log(std::string(reinterpret_cast<const char*>(data), size));
  std::ostringstream out;
  try {
    (void)sp::can::decode_log(db, log, out, "fuzz.log");
  } catch (const sp::can::CandumpError&) {
    // malformed log line: refused with its line number
  }
  return 0;
}
