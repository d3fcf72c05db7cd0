// The same loop driven the other way round: `speedpilot track reverse FILE --out FILE`.
//
// Contract: the reversed spec has the same road (same start/finish line, same asphalt) with the
// segments in reverse order and every turn mirrored (a left turn becomes a right one), the start
// heading turned by 180 deg, and each feature moved to s' = L - s of its far end with its sides
// swapped (left <-> right, chicane shifts and triangle offsets negated), so it stands at the same
// place in the world. A lead vehicle keeps its stop; a leave point that would come before the
// stop in the new direction becomes "end of the lap". Reversing twice gives the original spec
// (up to floating-point rounding), except for such a dropped leave point.
#pragma once

#include "track_sim/track_spec.h"

namespace sp::sim {

TrackSpec reverse_track(const TrackSpec& spec);

}  // namespace sp::sim
