// Typed encode/decode of speedpilot's own messages (assets/can/speedpilot.dbc), on top of the
// generic DBC codec, so callers never touch signal names or bit layouts.
//
// Contract: the constructor checks that the database defines every message and signal used
// here and throws std::invalid_argument naming what is missing (load time). encode_* fill in
// the rolling counter (low 4 bits of `counter`) and the CHECKSUM (checksum.h); they return an
// EncodeResult whose error is set for non-finite inputs (nothing to send), and whose clamped
// list names values limited to the DBC range. decode_* return nullopt for a frame of another
// id or the wrong dlc; they do not check counters or checksums (MessageChecker does).
#pragma once

#include <cstdint>
#include <optional>

#include "vehicle_io/can/can_frame.h"
#include "vehicle_io/can/dbc_database.h"
#include "vehicle_io/can/signal_codec.h"

namespace sp::can {

inline constexpr const char* kAppNode = "SPEEDPILOT";
inline constexpr const char* kVehicleNode = "VEHICLE";

enum class AppState : std::uint8_t {
  kDisengaged = 0,
  kEngaged,
  kSoftDisable,
  kMinimalRiskStop,
  kFault
};
enum class DbwState : std::uint8_t { kManual = 0, kReady, kActive, kOverride, kFault };

struct AccelRequest {
  double accel_mps2 = 0.0;  ///< negative brakes
  bool enable = false;
};
struct SteerRequest {
  double curvature_1pm = 0.0;  ///< positive turns left
  bool enable = false;
};
struct AppHeartbeat {
  AppState state = AppState::kDisengaged;
};
struct CarHeartbeat {
  DbwState state = DbwState::kManual;
};
struct VehicleSpeed {
  double speed_mps = 0.0;
  bool valid = false;
};
struct VehicleMotion {
  double accel_mps2 = 0.0;
  double yaw_rate_rps = 0.0;
  double curvature_1pm = 0.0;  ///< positive turns left
};
struct Localization {
  double s_m = 0.0;          ///< arc length along the mapped lap
  double lateral_m = 0.0;    ///< left of the lane centre
  double heading_error_rad = 0.0;
  bool valid = false;
};
struct WheelSpeeds {
  double fl_mps = 0.0, fr_mps = 0.0, rl_mps = 0.0, rr_mps = 0.0;
};
struct DriverInput {
  bool brake_pressed = false;
  bool gas_pressed = false;
  bool engage_button = false;
  bool cancel_button = false;
  double gas_pedal_pct = 0.0;
  double steer_torque_nm = 0.0;  ///< positive to the left
};
struct RangeReading {
  double distance_m = 0.0;
  bool valid = false;
};

class SpeedpilotCodec {
 public:
  explicit SpeedpilotCodec(const Database& db);  ///< `db` must outlive the codec

  [[nodiscard]] const Database& database() const { return db_; }

  [[nodiscard]] EncodeResult encode_accel_request(double accel_mps2, bool enable,
                                                  std::uint8_t counter) const;
  [[nodiscard]] EncodeResult encode_steer_request(double curvature_1pm, bool enable,
                                                  std::uint8_t counter) const;
  [[nodiscard]] EncodeResult encode_app_heartbeat(AppState state, std::uint8_t counter) const;
  [[nodiscard]] EncodeResult encode_car_heartbeat(DbwState state, std::uint8_t counter) const;
  [[nodiscard]] EncodeResult encode_vehicle_speed(const VehicleSpeed& v,
                                                  std::uint8_t counter) const;
  [[nodiscard]] EncodeResult encode_wheel_speeds(const WheelSpeeds& w, std::uint8_t counter) const;
  [[nodiscard]] EncodeResult encode_vehicle_motion(const VehicleMotion& m, std::uint8_t counter) const;
  [[nodiscard]] EncodeResult encode_localization(const Localization& l, std::uint8_t counter) const;
  [[nodiscard]] EncodeResult encode_driver_input(const DriverInput& d, std::uint8_t counter) const;
  [[nodiscard]] EncodeResult encode_range(const RangeReading& r, std::uint8_t counter) const;

  [[nodiscard]] std::optional<AccelRequest> decode_accel_request(const CanFrame& f) const;
  [[nodiscard]] std::optional<SteerRequest> decode_steer_request(const CanFrame& f) const;
  [[nodiscard]] std::optional<AppHeartbeat> decode_app_heartbeat(const CanFrame& f) const;
  [[nodiscard]] std::optional<CarHeartbeat> decode_car_heartbeat(const CanFrame& f) const;
  [[nodiscard]] std::optional<VehicleSpeed> decode_vehicle_speed(const CanFrame& f) const;
  [[nodiscard]] std::optional<WheelSpeeds> decode_wheel_speeds(const CanFrame& f) const;
  [[nodiscard]] std::optional<VehicleMotion> decode_vehicle_motion(const CanFrame& f) const;
  [[nodiscard]] std::optional<Localization> decode_localization(const CanFrame& f) const;
  [[nodiscard]] std::optional<DriverInput> decode_driver_input(const CanFrame& f) const;
  [[nodiscard]] std::optional<RangeReading> decode_range(const CanFrame& f) const;

  /// Generic: encode `values` into message `m`, then set COUNTER and CHECKSUM.
  [[nodiscard]] EncodeResult encode_with_integrity(const Message& m,
                                                   std::map<std::string, double> values,
                                                   std::uint8_t counter) const;

  const Message& accel_request;
  const Message& steer_request;
  const Message& app_heartbeat;
  const Message& car_heartbeat;
  const Message& vehicle_speed;
  const Message& wheel_speeds;
  const Message& vehicle_motion;
  const Message& localization;
  const Message& driver_input;
  const Message& range;

 private:
  const Database& db_;
};

}  // namespace sp::can
