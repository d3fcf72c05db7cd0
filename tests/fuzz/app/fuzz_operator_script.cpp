// libFuzzer target: arbitrary bytes as a demo operator script (runtime/sim/operator_script.h).
// It must parse or throw std::runtime_error "FILE:LINE: reason"; then every event is replayed
// through due() so the parsed form is exercised.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "runtime/sim/operator_script.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    sp::rt::OperatorScript s = sp::rt::OperatorScript::parse(text, "fuzz.txt");
    std::size_t n = 0;
    for (const auto& e : s.events()) n += s.due(e.t_s).size();
    if (n != s.events().size()) __builtin_trap();  // every event is due exactly once
  } catch (const std::runtime_error&) {
  }
  return 0;
}
