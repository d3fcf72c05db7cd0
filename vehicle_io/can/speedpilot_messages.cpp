#include "vehicle_io/can/speedpilot_messages.h"

#include <stdexcept>

#include "vehicle_io/can/checksum.h"

namespace sp::can {
namespace {

const Message& require(const Database& db, const char* name,
                       std::initializer_list<const char*> signals) {
  const Message* m = db.find(name);
  if (m == nullptr)
    throw std::invalid_argument(db.source + ": speedpilot message " + std::string(name) +
                                " missing");
  for (const char* s : signals) {
    if (m->find_signal(s) == nullptr) {
      throw std::invalid_argument(db.source + ": " + std::string(name) + " lacks signal " + s);
    }
  }
  const Signal* cs = m->find_signal("CHECKSUM");
  if (cs->length != 8 || cs->start_bit % 8 != 0 || cs->byte_order != ByteOrder::kIntel) {
    throw std::invalid_argument(db.source + ": " + std::string(name) +
                                ".CHECKSUM must be one Intel byte");
  }
  return *m;
}

/// Signal values of `f` if it is message `m` with the right dlc.
std::optional<DecodeResult> decode_if(const Message& m, const CanFrame& f) {
  if (f.id != m.id || f.extended != m.extended || f.dlc != m.dlc || f.rtr || f.error_frame)
    return std::nullopt;
  return decode_message(m, f);
}

double value(const DecodeResult& d, const char* name) {
  const DecodedSignal* s = d.find(name);
  return s != nullptr ? s->value : 0.0;
}

bool flag(const DecodeResult& d, const char* name) {
  return value(d, name) >= 0.5;
}

}  // namespace

SpeedpilotCodec::SpeedpilotCodec(const Database& db)
    : accel_request(
          require(db, "SP_ACCEL_REQUEST", {"ACCEL_REQ", "ACCEL_ENABLE", "COUNTER", "CHECKSUM"})),
      steer_request(require(db, "SP_STEER_REQUEST",
                            {"CURVATURE_REQ", "STEER_ENABLE", "COUNTER", "CHECKSUM"})),
      app_heartbeat(require(db, "SP_APP_HEARTBEAT", {"APP_STATE", "COUNTER", "CHECKSUM"})),
      car_heartbeat(require(db, "SP_CAR_HEARTBEAT", {"DBW_STATE", "COUNTER", "CHECKSUM"})),
      vehicle_speed(
          require(db, "SP_VEHICLE_SPEED", {"SPEED", "SPEED_VALID", "COUNTER", "CHECKSUM"})),
      wheel_speeds(require(db, "SP_WHEEL_SPEEDS",
                           {"WHEEL_SPEED_FL", "WHEEL_SPEED_FR", "WHEEL_SPEED_RL", "WHEEL_SPEED_RR",
                            "COUNTER", "CHECKSUM"})),
      vehicle_motion(require(db, "SP_VEHICLE_MOTION",
                             {"ACCEL", "YAW_RATE", "CURVATURE", "COUNTER", "CHECKSUM"})),
      localization(require(db, "SP_LOCALIZATION", {"ARC_LENGTH", "LATERAL", "HEADING_ERROR", "LOC_VALID",
                                                    "COUNTER", "CHECKSUM"})),
      driver_input(require(db, "SP_DRIVER_INPUT",
                           {"BRAKE_PRESSED", "GAS_PRESSED", "ENGAGE_BUTTON", "CANCEL_BUTTON",
                            "GAS_PEDAL", "STEER_TORQUE", "COUNTER", "CHECKSUM"})),
      range(require(db, "SP_RANGE_SENSOR", {"DISTANCE", "RANGE_VALID", "COUNTER", "CHECKSUM"})),
      db_(db) {}

EncodeResult SpeedpilotCodec::encode_with_integrity(const Message& m,
                                                    std::map<std::string, double> values,
                                                    std::uint8_t counter) const {
  values["COUNTER"] = static_cast<double>(counter & 0x0Fu);
  values.erase("CHECKSUM");
  EncodeResult r = encode_message(m, values);
  if (!r.ok()) return r;
  const Signal& cs = *m.find_signal("CHECKSUM");
  insert_raw(cs, speedpilot_checksum(r.frame, cs.start_bit / 8), r.frame);
  return r;
}

EncodeResult SpeedpilotCodec::encode_accel_request(double accel_mps2, bool enable,
                                                   std::uint8_t counter) const {
  return encode_with_integrity(
      accel_request, {{"ACCEL_REQ", accel_mps2}, {"ACCEL_ENABLE", enable ? 1.0 : 0.0}}, counter);
}
EncodeResult SpeedpilotCodec::encode_steer_request(double curvature_1pm, bool enable,
                                                   std::uint8_t counter) const {
  return encode_with_integrity(
      steer_request, {{"CURVATURE_REQ", curvature_1pm}, {"STEER_ENABLE", enable ? 1.0 : 0.0}},
      counter);
}
EncodeResult SpeedpilotCodec::encode_app_heartbeat(AppState state, std::uint8_t counter) const {
  return encode_with_integrity(app_heartbeat, {{"APP_STATE", static_cast<double>(state)}}, counter);
}
EncodeResult SpeedpilotCodec::encode_car_heartbeat(DbwState state, std::uint8_t counter) const {
  return encode_with_integrity(car_heartbeat, {{"DBW_STATE", static_cast<double>(state)}}, counter);
}
EncodeResult SpeedpilotCodec::encode_vehicle_speed(const VehicleSpeed& v,
                                                   std::uint8_t counter) const {
  return encode_with_integrity(
      vehicle_speed, {{"SPEED", v.speed_mps}, {"SPEED_VALID", v.valid ? 1.0 : 0.0}}, counter);
}
EncodeResult SpeedpilotCodec::encode_wheel_speeds(const WheelSpeeds& w,
                                                  std::uint8_t counter) const {
  return encode_with_integrity(wheel_speeds,
                               {{"WHEEL_SPEED_FL", w.fl_mps},
                                {"WHEEL_SPEED_FR", w.fr_mps},
                                {"WHEEL_SPEED_RL", w.rl_mps},
                                {"WHEEL_SPEED_RR", w.rr_mps}},
                               counter);
}
EncodeResult SpeedpilotCodec::encode_vehicle_motion(const VehicleMotion& m, std::uint8_t counter) const {
  return encode_with_integrity(
      vehicle_motion,
      {{"ACCEL", m.accel_mps2}, {"YAW_RATE", m.yaw_rate_rps}, {"CURVATURE", m.curvature_1pm}}, counter);
}
EncodeResult SpeedpilotCodec::encode_localization(const Localization& l, std::uint8_t counter) const {
  return encode_with_integrity(localization,
                               {{"ARC_LENGTH", l.s_m},
                                {"LATERAL", l.lateral_m},
                                {"HEADING_ERROR", l.heading_error_rad},
                                {"LOC_VALID", l.valid ? 1.0 : 0.0}},
                               counter);
}
EncodeResult SpeedpilotCodec::encode_driver_input(const DriverInput& d,
                                                  std::uint8_t counter) const {
  return encode_with_integrity(driver_input,
                               {{"BRAKE_PRESSED", d.brake_pressed ? 1.0 : 0.0},
                                {"GAS_PRESSED", d.gas_pressed ? 1.0 : 0.0},
                                {"ENGAGE_BUTTON", d.engage_button ? 1.0 : 0.0},
                                {"CANCEL_BUTTON", d.cancel_button ? 1.0 : 0.0},
                                {"GAS_PEDAL", d.gas_pedal_pct},
                                {"STEER_TORQUE", d.steer_torque_nm}},
                               counter);
}
EncodeResult SpeedpilotCodec::encode_range(const RangeReading& r, std::uint8_t counter) const {
  return encode_with_integrity(
      range, {{"DISTANCE", r.distance_m}, {"RANGE_VALID", r.valid ? 1.0 : 0.0}}, counter);
}

std::optional<AccelRequest> SpeedpilotCodec::decode_accel_request(const CanFrame& f) const {
  const auto d = decode_if(accel_request, f);
  if (!d) return std::nullopt;
  return AccelRequest{value(*d, "ACCEL_REQ"), flag(*d, "ACCEL_ENABLE")};
}
std::optional<SteerRequest> SpeedpilotCodec::decode_steer_request(const CanFrame& f) const {
  const auto d = decode_if(steer_request, f);
  if (!d) return std::nullopt;
  return SteerRequest{value(*d, "CURVATURE_REQ"), flag(*d, "STEER_ENABLE")};
}
std::optional<AppHeartbeat> SpeedpilotCodec::decode_app_heartbeat(const CanFrame& f) const {
  const auto d = decode_if(app_heartbeat, f);
  if (!d) return std::nullopt;
  const auto s = static_cast<int>(value(*d, "APP_STATE"));
  return AppHeartbeat{s <= static_cast<int>(AppState::kFault) ? static_cast<AppState>(s)
                                                              : AppState::kFault};
}
std::optional<CarHeartbeat> SpeedpilotCodec::decode_car_heartbeat(const CanFrame& f) const {
  const auto d = decode_if(car_heartbeat, f);
  if (!d) return std::nullopt;
  const auto s = static_cast<int>(value(*d, "DBW_STATE"));
  return CarHeartbeat{s <= static_cast<int>(DbwState::kFault) ? static_cast<DbwState>(s)
                                                              : DbwState::kFault};
}
std::optional<VehicleSpeed> SpeedpilotCodec::decode_vehicle_speed(const CanFrame& f) const {
  const auto d = decode_if(vehicle_speed, f);
  if (!d) return std::nullopt;
  return VehicleSpeed{value(*d, "SPEED"), flag(*d, "SPEED_VALID")};
}
std::optional<WheelSpeeds> SpeedpilotCodec::decode_wheel_speeds(const CanFrame& f) const {
  const auto d = decode_if(wheel_speeds, f);
  if (!d) return std::nullopt;
  return WheelSpeeds{value(*d, "WHEEL_SPEED_FL"), value(*d, "WHEEL_SPEED_FR"),
                     value(*d, "WHEEL_SPEED_RL"), value(*d, "WHEEL_SPEED_RR")};
}
std::optional<VehicleMotion> SpeedpilotCodec::decode_vehicle_motion(const CanFrame& f) const {
  const auto d = decode_if(vehicle_motion, f);
  if (!d) return std::nullopt;
  return VehicleMotion{value(*d, "ACCEL"), value(*d, "YAW_RATE"), value(*d, "CURVATURE")};
}
std::optional<Localization> SpeedpilotCodec::decode_localization(const CanFrame& f) const {
  const auto d = decode_if(localization, f);
  if (!d) return std::nullopt;
  return Localization{value(*d, "ARC_LENGTH"), value(*d, "LATERAL"), value(*d, "HEADING_ERROR"),
                      flag(*d, "LOC_VALID")};
}
std::optional<DriverInput> SpeedpilotCodec::decode_driver_input(const CanFrame& f) const {
  const auto d = decode_if(driver_input, f);
  if (!d) return std::nullopt;
  return DriverInput{flag(*d, "BRAKE_PRESSED"), flag(*d, "GAS_PRESSED"), flag(*d, "ENGAGE_BUTTON"),
                     flag(*d, "CANCEL_BUTTON"), value(*d, "GAS_PEDAL"),  value(*d, "STEER_TORQUE")};
}
std::optional<RangeReading> SpeedpilotCodec::decode_range(const CanFrame& f) const {
  const auto d = decode_if(range, f);
  if (!d) return std::nullopt;
  return RangeReading{value(*d, "DISTANCE"), flag(*d, "RANGE_VALID")};
}

}  // namespace sp::can
