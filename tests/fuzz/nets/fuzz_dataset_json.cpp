// libFuzzer target: arbitrary bytes as dataset.json (parse_dataset_json). An accepted index is
// written back and must parse to the same sequences (the writer's format round-trips).
#include <set>

#include "fuzz_file.h"
#include "nets/dataset/metadata_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = sp::fuzz::write_input("fuzz_dataset_json", data, size);
  try {
    const sp::data::DatasetIndex d = sp::data::parse_dataset_json(path);
    if (std::set<std::string>(d.sequences.begin(), d.sequences.end()).size() != d.sequences.size()) __builtin_trap();
    const std::string again = sp::data::dataset_to_json(d.meta, d.sequences);
    const auto& p2 = sp::fuzz::write_input("fuzz_dataset_json_rt", reinterpret_cast<const std::uint8_t*>(again.data()),
                                           again.size());
    if (sp::data::parse_dataset_json(p2).sequences != d.sequences) __builtin_trap();
  } catch (const sp::data::DatasetError&) {
  }
  return 0;
}
