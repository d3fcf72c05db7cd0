// libFuzzer target: arbitrary bytes as one run-log tick line (app/runlog/run_log.h). It must
// parse or throw std::runtime_error naming the source and line; a parsed line must write back
// to a line that parses to the same tick number.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "app/runlog/run_log.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string line(reinterpret_cast<const char*>(data), size);
  try {
    const sp::runlog::LoggedTick t = sp::runlog::tick_from_line(line, "fuzz.jsonl", 2);
    const std::string again = sp::runlog::tick_to_line(t.inputs, t.outputs);
    if (sp::runlog::tick_from_line(again, "again", 2).inputs.tick != t.inputs.tick) __builtin_trap();
  } catch (const std::runtime_error&) {
  }
  return 0;
}
