// Writes a TrackSpec as a YAML track file (docs/track_format.md) that load_track_spec() reads
// back to the same spec: the output of `track generate` and `track reverse`.
//
// Contract: numbers are printed in their shortest form after rounding to 1e-6 (1 um, 1e-6 deg,
// 1e-6 s), so a spec whose values are on that grid round-trips exactly and any other within 1e-6
// per value. Features are written grouped by type; areas keep their relative (drawing) order.
#pragma once

#include <string>

#include "track_sim/track_spec.h"

namespace sp::sim {

/// The YAML text; `header` (may hold several lines) is written first as `# ` comments.
std::string track_yaml(const TrackSpec& spec, const std::string& header = "");

}  // namespace sp::sim
