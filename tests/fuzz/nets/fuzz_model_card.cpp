// libFuzzer target: arbitrary bytes as a model card (read_card, torch-free). An accepted card
// describes a network within NetLimits (checked again here) and writes back to a card that
// reads to the same architecture.
#include "fuzz_file.h"
#include "nets/model_card.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = sp::fuzz::write_input("fuzz_model_card", data, size);
  try {
    const sp::nets::ModelCard c = sp::nets::read_card(path);
    if (c.net.parameter_count() > sp::nets::NetLimits::kMaxParameters) __builtin_trap();
    const std::string again = sp::nets::to_json(c).dump(2);
    const sp::nets::ModelCard d = sp::nets::card_from_text(again, "roundtrip.json");
    if (d.net.parameter_count() != c.net.parameter_count() || d.net.convs.size() != c.net.convs.size()) __builtin_trap();
  } catch (const sp::nets::ModelError&) {
  }
  return 0;
}
