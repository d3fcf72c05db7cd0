// libFuzzer target: arbitrary bytes as a candump log (any can-utils format). The streaming
// reader must call back with well-formed frames or report bad lines, never crash or throw in
// lenient mode; in strict mode the only exception is CandumpError. Every frame read is written
// back in the log format and must read back equal (the round trip canplayer relies on).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "vehicle_io/can/candump_log.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::istringstream in(text);
  std::string error;
  (void)sp::can::read_candump(
      in, "fuzz.log", {},
      [&](const sp::can::LogEntry& e) {
        if (!sp::can::is_well_formed(e.frame) && !e.frame.error_frame) std::abort();
        const std::string line = sp::can::format_candump_line(e);
        const auto back = sp::can::parse_candump_line(line, error);
        if (!back) std::abort();
        sp::can::LogEntry expect = e;
        // A plain line's stamp text (e.g. a date) is written back as seconds: same value.
        if (!(*back == expect)) std::abort();
      },
      [](const std::string& msg) {
        if (msg.rfind("fuzz.log:", 0) != 0) std::abort();
      });
  std::istringstream strict_in(text);
  try {
    (void)sp::can::read_candump(strict_in, "fuzz.log", {.strict = true},
                                [](const sp::can::LogEntry&) {});
  } catch (const sp::can::CandumpError&) {
    // the first bad line, with its number: expected for malformed input
  }
  return 0;
}
