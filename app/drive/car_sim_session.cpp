#include "app/drive/car_sim_session.h"

#include "runtime/sim/sim_camera.h"
#include "track_sim/rng.h"
#include "vehicle_io/can/dbc_load.h"

namespace sp::app {

CarSimSession::CarSimSession(const sim::Track& track, can::CanBus& bus, const CarSimOptions& o, FrameSink frames)
    : db_(std::make_unique<can::Database>(can::load_dbc_file(o.dbc_file, {.strict = true}))),
      codec_(std::make_unique<can::SpeedpilotCodec>(*db_)),
      frames_(std::move(frames)) {
  rt::SimCarConfig cc = o.car;
  cc.sim.seed = o.seed;
  const std::uint64_t camera_seed = sim::mix_seed(o.seed, 0xCA3E7Aull);
  std::unique_ptr<rt::SimCamera> camera;
  if (o.camera == "chase") {
    rt::ChaseMapCameraConfig chase;
    chase.seed = camera_seed;
    camera = std::make_unique<rt::ChaseMapCamera>(track, chase);
  } else {
    camera = std::make_unique<rt::ForwardCamera>(track, camera_seed);
  }
  car_ = std::make_unique<rt::SimCar>(track, cc, std::move(camera));
  gateway_ = std::make_unique<rt::CarGateway>(*codec_, bus, *car_);
}

void CarSimSession::sense() {
  car_->sense();
  gateway_->publish(car_->session().clock().now_s());
  if (auto f = car_->take_frame(); f && frames_) frames_(*f);
}

void CarSimSession::execute() { gateway_->execute(car_->session().clock().now_s()); }

}  // namespace sp::app
