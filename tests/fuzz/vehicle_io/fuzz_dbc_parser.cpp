// libFuzzer target: arbitrary bytes as DBC text. The parser, validator and builder must either
// return a Database or throw DbcError; anything else (crash, other exception, sanitizer report)
// is a finding. A parsed database is then dumped and every message decoded from the input's
// first bytes (as a classic and, for FD messages, as an FD frame), so the codec runs on whatever
// layouts the fuzzer invents. The first byte's low bit picks the lenient load, which must also
// end in a Database or a DbcError.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "vehicle_io/can/dbc_error.h"
#include "vehicle_io/can/dbc_load.h"
#include "vehicle_io/can/dbc_text.h"
#include "vehicle_io/can/signal_codec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const bool lenient = size > 0 && (data[0] & 1u) != 0;
    const sp::can::Database db = sp::can::parse_dbc_string(text, "fuzz.dbc", {.lenient = lenient});
    (void)sp::can::dump_dbc(db);
    sp::can::CanFrame frame;
    for (std::size_t i = 0; i < frame.data.size() && i < size; ++i) frame.data[i] = data[i];
    for (const auto& m : db.messages) {
      frame.id = m.id;
      frame.extended = m.extended;
      frame.fd = m.fd;
      frame.dlc = static_cast<std::uint8_t>(m.fd ? 64 : 8);
      const auto decoded = sp::can::decode_message(m, frame);
      (void)sp::can::format_decoded(m, decoded);
      std::map<std::string, double> values;
      for (const auto& d : decoded.signals) values[d.signal->name] = d.value;
      (void)sp::can::encode_message(m, values);
    }
  } catch (const sp::can::DbcError&) {
    // refused with file, line and reason: the expected outcome for malformed input
  }
  return 0;
}
