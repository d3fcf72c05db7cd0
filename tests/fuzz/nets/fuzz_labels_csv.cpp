// libFuzzer target: arbitrary bytes as a sequence's labels.csv (read_labels_csv).
#include "fuzz_file.h"
#include "nets/dataset/labels_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = sp::fuzz::write_input("fuzz_labels_csv", data, size);
  try {
    const auto rows = sp::data::read_labels_csv(path);
    for (const auto& r : rows)
      if (r.speed_mps < 0.0 || !(r.speed_mps <= sp::data::Limits::kMaxSpeedMps)) __builtin_trap();
  } catch (const sp::data::DatasetError&) {
  }
  return 0;
}
