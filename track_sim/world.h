// The Box2D 2.4 world of one track: ego vehicle, static cones and jersey barriers, the kinematic
// barrier arm, the warning triangle and the dynamic lead vehicle. Fixed-step only.
//
// Contract: step() advances exactly one physics step of dt_s (> 0) and returns the contacts
// that began during it, each naming the object the ego touched. Nothing here reads a clock.
#pragma once

#include <box2d/box2d.h>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/vehicle_state.h"
#include "track_sim/powertrain.h"
#include "track_sim/track.h"

namespace sp::sim {

enum class ObjectKind { Ego, Cone, Jersey, BarrierArm, Triangle, LeadVehicle };

struct Contact {
  ObjectKind kind = ObjectKind::Cone;
  std::string object;  ///< e.g. "cone#12", "barrier_arm", "lead_vehicle"
};

struct ObstacleHit {
  double distance_m = 0.0;  ///< along the ego's path, from its front bumper
  ObjectKind kind = ObjectKind::Cone;
  std::string object;
};

/// The four corners of a `length_m` x `width_m` rectangle centred at `centre`, turned `heading_rad`
/// (front left, front right, rear right, rear left).
[[nodiscard]] std::array<Eigen::Vector2d, 4> box_corners(const Eigen::Vector2d& centre, double heading_rad,
                                                         double length_m, double width_m);

class World {
 public:
  World(const Track& track, const VehicleParams& params);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Places the ego at rest at (s, lateral) on the centreline, heading along the lane + yaw.
  void reset_ego(double s_m, double lateral_m, double yaw_offset_rad, double speed_mps = 0.0);

  /// One fixed physics step: actuators, tyre forces, Box2D solve. dt_s must be > 0.
  std::vector<Contact> step(const ActuatorCommand& cmd, double dt_s);

  [[nodiscard]] VehicleState ego() const;
  /// The ego's four corners (for off-track checks and drawing).
  [[nodiscard]] std::array<Eigen::Vector2d, 4> ego_corners() const;
  [[nodiscard]] const VehicleParams& params() const { return params_; }

  // --- scenario actuators ------------------------------------------------------------
  /// Barrier arm opening in [0 closed, 1 open]; the arm moves toward `target` at its swing rate.
  void set_barrier_target(std::size_t index, double target_open);
  [[nodiscard]] double barrier_open_fraction(std::size_t index) const;
  [[nodiscard]] std::size_t barrier_count() const { return barriers_.size(); }
  /// The arm's two end points (for the renderer and the map).
  [[nodiscard]] std::pair<Eigen::Vector2d, Eigen::Vector2d> barrier_arm(std::size_t index) const;

  void place_triangle(std::size_t index);
  void remove_triangle(std::size_t index);
  [[nodiscard]] bool triangle_present(std::size_t index) const;

  void spawn_lead(double s_m, double speed_mps);
  void despawn_lead();
  void set_lead_speed(double speed_mps) { lead_target_mps_ = speed_mps; }
  [[nodiscard]] bool lead_present() const { return lead_ != nullptr; }
  [[nodiscard]] Pose2 lead_pose() const;
  [[nodiscard]] double lead_speed_mps() const;
  [[nodiscard]] double lead_s_m() const { return lead_s_m_; }

  /// Nearest obstacle along the ego's path ahead (Box2D ray casts following the lane at the
  /// ego's current lateral offset, spread across the car's width at most 0.25 m apart, so that
  /// even a cone cannot pass between them), within range_m. Open barrier arms are not obstacles.
  [[nodiscard]] std::optional<ObstacleHit> obstacle_ahead(double range_m) const;

  /// Every solid object within range_m of `centre` as bounding circles (cones; jersey blocks,
  /// barrier arms that are not fully open and the lead car as chains of circles along their
  /// length; warning triangles that are present), nearest first. What a perfect object
  /// detector reports: the privileged perception of the swept-path guard.
  struct ObstacleCircle {
    Eigen::Vector2d centre;
    double radius_m = 0.0;
    ObjectKind kind = ObjectKind::Cone;
  };
  [[nodiscard]] std::vector<ObstacleCircle> obstacles_near(const Eigen::Vector2d& centre, double range_m) const;

  /// FNV-1a hash of every body's position, angle and velocity: two runs are identical iff their
  /// hashes agree (the determinism test, as Box2D's own test_determinism does).
  [[nodiscard]] std::uint64_t state_hash() const;

  /// The ego's arc length on the centreline (tracked, so it never jumps across the infield).
  [[nodiscard]] double ego_s_m() const { return ego_s_m_; }
  /// The ego's powertrain state: the traction/brake acceleration it achieved last step (m/s^2).
  [[nodiscard]] double ego_achieved_accel_mps2() const { return powertrain_.achieved_accel_mps2(); }

 private:
  struct Barrier {
    b2Body* body = nullptr;
    Eigen::Vector2d pivot;
    double closed_angle = 0.0;
    double open_angle = 0.0;
    double length_m = 0.0;
    double target_open = 1.0;
    double rate_rps = 0.0;
  };
  struct TriangleSlot {
    Eigen::Vector2d pos;
    double heading = 0.0;
    b2Body* body = nullptr;
  };
  class ContactRecorder;

  b2Body* make_static_box(const Eigen::Vector2d& c, double heading, double len, double wid,
                          ObjectKind kind, int id);
  void tag(b2Body* body, ObjectKind kind, int id);
  void step_barriers(double dt_s);
  void step_lead(double dt_s);
  void step_ego(const ActuatorCommand& cmd, double dt_s);

  const Track& track_;
  VehicleParams params_;
  std::unique_ptr<b2World> world_;
  std::unique_ptr<ContactRecorder> recorder_;
  b2Body* ego_ = nullptr;
  Powertrain powertrain_;
  double curvature_1pm_ = 0.0;
  double accel_mps2_ = 0.0;
  double ego_s_m_ = 0.0;
  std::vector<Barrier> barriers_;
  std::vector<TriangleSlot> triangles_;
  b2Body* lead_ = nullptr;
  double lead_s_m_ = 0.0;
  double lead_target_mps_ = 0.0;
  std::vector<std::pair<ObjectKind, int>> tags_;  ///< indexed by body user data
};

std::string object_name(ObjectKind kind, int id);

}  // namespace sp::sim
