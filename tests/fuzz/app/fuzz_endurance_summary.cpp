// libFuzzer target: arbitrary bytes as an endurance summary, one track's or a suite's
// (app/endurance/endurance.h, what `endurance merge` reads). It must parse or throw data::DatasetError "FILE:LINE: field:
// reason"; a parsed summary must write back to JSON that parses to the same JSON (the figures
// round-trip exactly), and merge with itself must be refused (every lap twice).
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/endurance/endurance.h"
#include "nets/dataset/types.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const std::vector<sp::app::EnduranceResult> r = sp::app::parse_endurance_json(text, "fuzz.json");
    const std::string out = sp::app::suite_json(r);
    if (sp::app::suite_json(sp::app::parse_endurance_json(out, "again.json")) != out) __builtin_trap();
    if (!r.front().laps.empty()) {
      try {
        (void)sp::app::merge_endurance_files({r, r}, {"a", "b"});
        __builtin_trap();  // a lap in two summaries was accepted
      } catch (const std::invalid_argument&) {
      }
    }
  } catch (const sp::data::DatasetError&) {
  }
  return 0;
}
