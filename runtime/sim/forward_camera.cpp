#include "runtime/sim/forward_camera.h"

#include "track_sim/rng.h"

namespace sp::rt {

ForwardCamera::ForwardCamera(const sim::Track& track, std::uint64_t seed, bool randomize_appearance)
    : renderer_(track), seed_(seed), randomize_(randomize_appearance) {}

cv::Mat ForwardCamera::capture(const sim::SimSession& session, std::uint64_t sequence) {
  const int lap = session.laps().laps_done();
  if (lap != lap_) {
    lap_ = lap;
    const std::uint64_t s = sim::mix_seed(seed_, static_cast<std::uint64_t>(lap));
    renderer_.set_appearance(randomize_ ? sim::Appearance::draw(s) : sim::Appearance::neutral(s));
  }
  return renderer_.render(session.world(), sequence);
}

}  // namespace sp::rt
