// libFuzzer target: arbitrary bytes as a track file. parse_track_spec() and the Track built from
// its spec must either succeed or throw TrackFileError; anything else (crash, hang, another
// exception, a sanitizer report, memory past the fuzzer's limit) is a finding. An accepted track
// is also written back (track_writer.h), read again, and reversed (track_reverse.h): both must
// load, since the writer and the reversal promise a valid file for a valid spec.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "track_sim/track.h"
#include "track_sim/track_loader.h"
#include "track_sim/track_reverse.h"
#include "track_sim/track_writer.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  sp::sim::TrackSpec spec;
  try {
    spec = sp::sim::parse_track_spec(text, "fuzz.yaml");
    const sp::sim::Track track(spec);
    (void)track.cones().size();
  } catch (const sp::sim::TrackFileError&) {
    return 0;
  }
  // Accepted: the written form and the reversed track must load too.
  const sp::sim::TrackSpec again = sp::sim::parse_track_spec(sp::sim::track_yaml(spec), "written.yaml");
  const sp::sim::Track written(again);
  const sp::sim::Track reversed(sp::sim::reverse_track(again));
  if (written.spec().segments.size() != spec.segments.size()) std::abort();
  return 0;
}
