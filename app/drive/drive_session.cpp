#include "app/drive/drive_session.h"

#include "vehicle_io/can/dbc_load.h"

namespace sp::app {

DriveSession::DriveSession(can::CanBus& bus, const Clock& clock, rt::CameraSource* camera, rt::Policies policies,
                           const rt::MapView* map, const DriveOptions& o)
    : db_(std::make_unique<can::Database>(can::load_dbc_file(o.dbc_file, {.strict = true}))),
      codec_(std::make_unique<can::SpeedpilotCodec>(*db_)),
      vehicle_(std::make_unique<rt::CanVehicle>(*codec_, bus, clock, camera, o.nominal_dt_s)),
      loop_(std::make_unique<rt::ControlLoop>(o.loop, *vehicle_, std::move(policies), map)) {}

DriveSession::~DriveSession() { finish(); }

const rt::TickRecord& DriveSession::tick() {
  const rt::TickRecord& r = loop_->tick();
  ++summary_.ticks;
  if (r.new_frame) ++summary_.frames;
  const sup::SupervisorDecision& d = r.outputs->decision;
  if (d.active) summary_.engaged_s += r.inputs->supervisor.dt_s;
  for (const sup::Event& e : d.events) {
    if (e.kind == sup::EventKind::kTakeoverRequest || e.kind == sup::EventKind::kMinimalRiskStop ||
        e.kind == sup::EventKind::kCommandReplaced)
      ++summary_.interventions;
  }
  summary_.end_state = std::string(sup::state_name(d.state));
  return r;
}

void DriveSession::finish() {
  if (finished_) return;
  finished_ = true;
  vehicle_->shutdown();
}

}  // namespace sp::app
