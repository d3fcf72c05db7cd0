// libFuzzer target: arbitrary bytes as the speed controller's YAML and as its fuzzy rule base
// (.fll). Each must load or throw ctl::LoadError; anything else (crash, another exception, a
// sanitizer report, a hang past libFuzzer's timeout) is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "controllers/fuzzy_gain_scheduler.h"
#include "controllers/load_error.h"
#include "controllers/speed_config_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)sp::ctl::parse_speed_setup(text, "fuzz.yaml", SPEEDPILOT_SOURCE_DIR "/assets/controllers");
  } catch (const sp::ctl::LoadError&) {
  }
  try {
    (void)sp::ctl::FuzzyGainScheduler::from_string(text, "fuzz.fll");
  } catch (const sp::ctl::LoadError&) {
  }
  return 0;
}
