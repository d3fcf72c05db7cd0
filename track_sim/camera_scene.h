// The 3D scene the camera draws: convex faces (world coordinates, outward normal, base colour)
// grouped into meshes with a bounding sphere for culling. Static meshes (cones, jersey
// barriers) are built once from the track; dynamic ones (the barrier arm at its true pose from
// World::barrier_arm, the warning triangle while present, the lead vehicle) every frame.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <vector>

#include "common/vehicle_state.h"
#include "track_sim/track.h"
#include "track_sim/world.h"

namespace sp::sim {

struct Face {
  std::vector<Eigen::Vector3d> pts;  ///< convex, counter-clockwise seen from outside
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  std::array<double, 3> bgr{128, 128, 128};
  bool emissive = false;   ///< lights: not shaded
  bool two_sided = false;  ///< thin plates (signs, the triangle)
  double depth_bias_m = 0.0;  ///< decals: drawn after the face they sit on
};

struct Mesh {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius_m = 1.0;
  std::vector<Face> faces;
  /// Shadow footprint on the ground (convex, world x/y) and the caster's height.
  std::vector<Eigen::Vector2d> footprint;
  double height_m = 0.0;
  /// The STOP sign's centre and plane axes, for its lettering.
  std::optional<std::array<Eigen::Vector3d, 3>> stop_text;
};

/// What moves: taken from the world each frame.
struct SceneState {
  struct Barrier {
    Eigen::Vector2d pivot, tip;
    double road_heading_rad = 0.0;
  };
  std::vector<Barrier> barriers;
  std::vector<Pose2> triangles;  ///< present triangles only
  std::optional<Pose2> lead;
  bool lead_braking = false;
};

SceneState capture_scene(const World& world, const Track& track);

/// Cones and jersey barriers of the track.
std::vector<Mesh> build_static_meshes(const Track& track);
/// Barrier arms with posts and stop signs, triangles, the lead vehicle.
std::vector<Mesh> build_dynamic_meshes(const SceneState& scene, const std::array<double, 3>& lead_bgr);

// Builders (also used by tests).
void add_box(Mesh& m, const Eigen::Vector2d& centre, double heading_rad, double length_m, double width_m,
             double z0_m, double z1_m, const std::array<double, 3>& bgr, double top_scale = 1.0);
void add_frustum(Mesh& m, const Eigen::Vector2d& centre, double r0_m, double r1_m, double z0_m, double z1_m,
                 int sides, const std::array<double, 3>& bgr);
void finish_mesh(Mesh& m);

}  // namespace sp::sim
