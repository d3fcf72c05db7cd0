// libFuzzer target: arbitrary bytes as sequence.json (parse_sequence_json), then the accepted
// info is serialised again (sequence_to_json re-parses its appearance JSON).
#include "fuzz_file.h"
#include "nets/dataset/metadata_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = sp::fuzz::write_input("fuzz_sequence_json", data, size);
  try {
    const sp::data::SequenceInfo s = sp::data::parse_sequence_json(path);
    (void)sp::data::sequence_to_json(s);
  } catch (const sp::data::DatasetError&) {
  }
  return 0;
}
