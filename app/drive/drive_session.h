// `speedpilot drive`: the one runtime on a car behind the CAN link — frames from a camera
// (V4L2 device, video file or a frame pipe), vehicle state and the operator's pedals and
// engage button from the bus, requests to the bus, the supervisor and the tree as in the demo,
// a run log. The same loop as every other command; only the vehicle port differs.
//
// Contract: tick() is one control tick (ControlLoop::tick); finish() sends the disabled zero
// requests and the "disengaged" heartbeat (rt::CanVehicle::shutdown) — call it on every exit
// path, Ctrl-C included. Construction throws on a bad DBC, tree, controller or model file.
#pragma once

#include <memory>
#include <string>

#include "runtime/camera_source.h"
#include "runtime/can/can_vehicle.h"
#include "runtime/control_loop.h"
#include "runtime/map_view.h"
#include "vehicle_io/can/dbc_database.h"

namespace sp::app {

struct DriveOptions {
  std::string dbc_file = "assets/can/speedpilot.dbc";
  rt::LoopConfig loop;
  double nominal_dt_s = 0.01;  ///< control period (100 Hz)
};

struct DriveSummary {
  std::uint64_t ticks = 0;
  std::uint64_t frames = 0;
  double engaged_s = 0.0;
  std::uint64_t interventions = 0;  ///< takeover requests, minimal-risk stops, replaced commands
  std::string end_state;
};

class DriveSession {
 public:
  /// bus, clock, camera and map (may be null) outlive the session.
  DriveSession(can::CanBus& bus, const Clock& clock, rt::CameraSource* camera, rt::Policies policies,
               const rt::MapView* map, const DriveOptions& options);
  ~DriveSession();

  const rt::TickRecord& tick();
  void finish();
  [[nodiscard]] bool finished() const { return vehicle_->finished(); }
  [[nodiscard]] rt::CanVehicle& vehicle() { return *vehicle_; }
  [[nodiscard]] rt::ControlLoop& loop() { return *loop_; }
  [[nodiscard]] const DriveSummary& summary() const { return summary_; }

 private:
  std::unique_ptr<can::Database> db_;
  std::unique_ptr<can::SpeedpilotCodec> codec_;
  std::unique_ptr<rt::CanVehicle> vehicle_;
  std::unique_ptr<rt::ControlLoop> loop_;
  DriveSummary summary_;
  bool finished_ = false;
};

}  // namespace sp::app
