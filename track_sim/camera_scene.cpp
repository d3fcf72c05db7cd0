#include "track_sim/camera_scene.h"

#include <cmath>

namespace sp::sim {
namespace {

using Bgr = std::array<double, 3>;
const Bgr kConeOrange{20, 110, 245};
const Bgr kConeWhite{235, 235, 235};
const Bgr kConcrete{175, 178, 180};
const Bgr kArmRed{35, 30, 215};
const Bgr kArmWhite{240, 240, 240};
const Bgr kPostGrey{120, 120, 125};
const Bgr kSignRed{30, 25, 200};
const Bgr kTriangleRed{30, 30, 220};
const Bgr kTriangleInner{80, 120, 250};
const Bgr kTyre{25, 25, 25};
const Bgr kGlass{45, 40, 35};
const Bgr kTailLight{30, 30, 150};
const Bgr kBrakeLight{60, 60, 255};
const Bgr kPlate{225, 225, 225};

constexpr double kArmHeight_m = 1.0;     ///< centre of the arm above the ground
constexpr double kArmThick_m = 0.18;     ///< visible height of the boom (reflective skirt)
constexpr double kStripe_m = 0.5;
constexpr double kSignCentre_m = 1.9;
constexpr double kSignRadius_m = 0.4;
constexpr double kTriangleSide_m = 0.7;  ///< as in World
constexpr double kLeadLength_m = 4.2;    ///< as in World
constexpr double kLeadWidth_m = 1.8;

Eigen::Vector3d at(const Eigen::Vector2d& p, double z) { return {p.x(), p.y(), z}; }

Face plate(std::vector<Eigen::Vector3d> pts, const Bgr& bgr, double bias = 0.0, bool emissive = false) {
  Face f;
  f.pts = std::move(pts);
  const Eigen::Vector3d n = (f.pts[1] - f.pts[0]).cross(f.pts[2] - f.pts[0]);
  f.normal = n.normalized();
  f.bgr = bgr;
  f.two_sided = true;
  f.depth_bias_m = bias;
  f.emissive = emissive;
  return f;
}

/// Regular polygon in the vertical plane through c with horizontal axis `u`.
std::vector<Eigen::Vector3d> vertical_ngon(const Eigen::Vector3d& c, const Eigen::Vector3d& u, double r, int n,
                                           double phase) {
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < n; ++i) {
    const double a = phase + 2.0 * M_PI * i / n;
    out.push_back(c + r * (std::cos(a) * u + std::sin(a) * Eigen::Vector3d::UnitZ()));
  }
  return out;
}

void add_barrier(Mesh& m, const SceneState::Barrier& b) {
  const Eigen::Vector2d d = b.tip - b.pivot;
  const double len = d.norm();
  const double h = std::atan2(d.y(), d.x());
  const Eigen::Vector2d dir = d / std::max(len, 1e-6);
  const int n = std::max(1, static_cast<int>(std::ceil(len / kStripe_m)));
  for (int i = 0; i < n; ++i) {
    const double a = i * len / n, e = (i + 1) * len / n;
    add_box(m, b.pivot + dir * (0.5 * (a + e)), h, e - a, 0.1, kArmHeight_m - kArmThick_m / 2,
            kArmHeight_m + kArmThick_m / 2, i % 2 ? kArmWhite : kArmRed);
  }
  add_box(m, b.pivot, b.road_heading_rad, 0.3, 0.3, 0.0, 1.15, kPostGrey);
  // Stop sign on its pole behind the post, facing oncoming traffic.
  const Eigen::Vector2d fwd(std::cos(b.road_heading_rad), std::sin(b.road_heading_rad));
  const Eigen::Vector2d pole = b.pivot + 0.35 * fwd;
  add_box(m, pole, b.road_heading_rad, 0.07, 0.07, 0.0, kSignCentre_m, kPostGrey);
  const Eigen::Vector3d c = at(pole - 0.06 * fwd, kSignCentre_m);
  const Eigen::Vector3d u(fwd.y(), -fwd.x(), 0.0);  // to the driver's right
  // Counter-clockwise as seen by a driver approaching along fwd: normal -fwd.
  std::vector<Eigen::Vector3d> outer = vertical_ngon(c, -u, kSignRadius_m, 8, M_PI / 8);
  std::vector<Eigen::Vector3d> inner = vertical_ngon(c - 0.01 * at(fwd, 0.0), -u, kSignRadius_m * 0.88, 8, M_PI / 8);
  m.faces.push_back(plate(outer, kArmWhite));
  m.faces.push_back(plate(inner, kSignRed, 0.05));
  m.stop_text = std::array<Eigen::Vector3d, 3>{c - 0.02 * at(fwd, 0.0), u, Eigen::Vector3d::UnitZ()};
}

void add_triangle(Mesh& m, const Pose2& p) {
  const Eigen::Vector2d pos(p.x_m, p.y_m);
  const Eigen::Vector2d fwd(std::cos(p.yaw_rad), std::sin(p.yaw_rad));
  const Eigen::Vector3d u(fwd.y(), -fwd.x(), 0.0);
  const double hgt = kTriangleSide_m * std::sqrt(3.0) / 2.0;
  const Eigen::Vector3d base = at(pos, 0.03);
  auto tri = [&](double scale, double lift, double back) {
    const Eigen::Vector3d c = base - back * at(fwd, 0.0) + Eigen::Vector3d(0, 0, lift);
    return std::vector<Eigen::Vector3d>{c - u * (kTriangleSide_m * scale / 2), c + u * (kTriangleSide_m * scale / 2),
                                        c + Eigen::Vector3d(0, 0, hgt * scale)};
  };
  m.faces.push_back(plate(tri(1.0, 0.0, 0.0), kTriangleRed));
  m.faces.push_back(plate(tri(0.55, hgt * 0.17, 0.01), kTriangleInner, 0.05));
  add_box(m, pos, p.yaw_rad, 0.35, 0.5, 0.0, 0.03, kPostGrey);
}

void add_lead(Mesh& m, const Pose2& p, const Bgr& paint, bool braking) {
  const Eigen::Vector2d c(p.x_m, p.y_m);
  const Eigen::Vector2d fwd(std::cos(p.yaw_rad), std::sin(p.yaw_rad));
  const Eigen::Vector2d left(-fwd.y(), fwd.x());
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0})
      add_box(m, c + fwd * (sx * 1.3) + left * (sy * 0.75), p.yaw_rad, 0.65, 0.25, 0.0, 0.5, kTyre);
  add_box(m, c, p.yaw_rad, kLeadLength_m, kLeadWidth_m, 0.28, 0.95, paint);
  add_box(m, c - fwd * 0.35, p.yaw_rad, 2.3, kLeadWidth_m * 0.92, 0.95, 1.45, paint, 0.82);
  // Rear decals, on the rear faces (normal -fwd).
  const Eigen::Vector3d r = at(-fwd, 0.0);
  const Eigen::Vector3d l3 = at(left, 0.0);
  const Eigen::Vector3d rear_body = at(c - fwd * (kLeadLength_m / 2 + 0.01), 0.0);
  const Eigen::Vector3d rear_cabin = at(c - fwd * (0.35 + 1.15 + 0.01), 0.0);
  auto quad = [&](const Eigen::Vector3d& base, double y0, double y1, double z0, double z1) {
    return std::vector<Eigen::Vector3d>{base + l3 * y1 + Eigen::Vector3d(0, 0, z0), base + l3 * y0 + Eigen::Vector3d(0, 0, z0),
                                        base + l3 * y0 + Eigen::Vector3d(0, 0, z1), base + l3 * y1 + Eigen::Vector3d(0, 0, z1)};
  };
  (void)r;
  const double cw = kLeadWidth_m * 0.92 / 2;
  m.faces.push_back(plate(quad(rear_cabin, -cw * 0.85 * 0.9, cw * 0.85 * 0.9, 1.0, 1.40), kGlass, 0.1));
  const Bgr light = braking ? kBrakeLight : kTailLight;
  m.faces.push_back(plate(quad(rear_body, 0.55, 0.85, 0.70, 0.88), light, 0.1, braking));
  m.faces.push_back(plate(quad(rear_body, -0.85, -0.55, 0.70, 0.88), light, 0.1, braking));
  m.faces.push_back(plate(quad(rear_body, -0.26, 0.26, 0.40, 0.52), kPlate, 0.1));
  m.footprint = {c + fwd * 2.1 + left * 0.9, c - fwd * 2.1 + left * 0.9, c - fwd * 2.1 - left * 0.9,
                 c + fwd * 2.1 - left * 0.9};
  m.height_m = 1.45;
}

}  // namespace

void add_box(Mesh& m, const Eigen::Vector2d& centre, double heading_rad, double length_m, double width_m,
             double z0_m, double z1_m, const Bgr& bgr, double top_scale) {
  const Eigen::Vector2d f(std::cos(heading_rad), std::sin(heading_rad));
  const Eigen::Vector2d l(-f.y(), f.x());
  std::array<Eigen::Vector3d, 8> v;
  const double sx[4] = {1, -1, -1, 1}, sy[4] = {1, 1, -1, -1};
  for (int i = 0; i < 4; ++i) {
    v[static_cast<std::size_t>(i)] = at(centre + f * (sx[i] * length_m / 2) + l * (sy[i] * width_m / 2), z0_m);
    v[static_cast<std::size_t>(i + 4)] =
        at(centre + f * (sx[i] * length_m / 2 * top_scale) + l * (sy[i] * width_m / 2 * top_scale), z1_m);
  }
  auto face = [&](std::initializer_list<int> idx) {
    Face fc;
    for (int i : idx) fc.pts.push_back(v[static_cast<std::size_t>(i)]);
    fc.normal = (fc.pts[1] - fc.pts[0]).cross(fc.pts[2] - fc.pts[0]).normalized();
    fc.bgr = bgr;
    m.faces.push_back(std::move(fc));
  };
  face({4, 5, 6, 7});  // top, counter-clockwise from above
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    face({j, i, i + 4, j + 4});
  }
}

void add_frustum(Mesh& m, const Eigen::Vector2d& c, double r0, double r1, double z0, double z1, int sides,
                 const Bgr& bgr) {
  for (int i = 0; i < sides; ++i) {
    const double a = 2.0 * M_PI * i / sides, b = 2.0 * M_PI * (i + 1) / sides;
    Face f;
    f.pts = {at(c + r0 * Eigen::Vector2d(std::cos(a), std::sin(a)), z0), at(c + r0 * Eigen::Vector2d(std::cos(b), std::sin(b)), z0),
             at(c + r1 * Eigen::Vector2d(std::cos(b), std::sin(b)), z1), at(c + r1 * Eigen::Vector2d(std::cos(a), std::sin(a)), z1)};
    f.normal = (f.pts[1] - f.pts[0]).cross(f.pts[2] - f.pts[0]).normalized();
    f.bgr = bgr;
    m.faces.push_back(std::move(f));
  }
}

void finish_mesh(Mesh& m) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
  for (const Face& f : m.faces)
    for (const auto& p : f.pts) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  m.centre = 0.5 * (lo + hi);
  m.radius_m = 0.5 * (hi - lo).norm();
}

SceneState capture_scene(const World& world, const Track& track) {
  SceneState s;
  const auto& specs = track.spec().barriers;
  for (std::size_t i = 0; i < world.barrier_count(); ++i) {
    const auto [pivot, tip] = world.barrier_arm(i);
    s.barriers.push_back({pivot, tip, track.centreline().heading_at(specs.at(i).s_m)});
  }
  const auto& tris = track.spec().triangles;
  for (std::size_t i = 0; i < tris.size(); ++i)
    if (world.triangle_present(i)) {
      const Eigen::Vector2d p = track.point_at(tris[i].s_m, tris[i].lateral_m);
      s.triangles.push_back({p.x(), p.y(), track.centreline().heading_at(tris[i].s_m)});
    }
  if (world.lead_present()) {
    s.lead = world.lead_pose();
    s.lead_braking = world.lead_speed_mps() < 0.5;
  }
  return s;
}

std::vector<Mesh> build_static_meshes(const Track& track) {
  std::vector<Mesh> out;
  for (const Eigen::Vector2d& c : track.cones()) {
    Mesh m;
    add_frustum(m, c, 0.17, 0.11, 0.02, 0.24, 8, kConeOrange);
    add_frustum(m, c, 0.11, 0.07, 0.24, 0.36, 8, kConeWhite);
    add_frustum(m, c, 0.07, 0.02, 0.36, 0.55, 8, kConeOrange);
    add_box(m, c, 0.0, 0.38, 0.38, 0.0, 0.02, {20, 40, 60});
    finish_mesh(m);
    m.footprint = {c + Eigen::Vector2d(0.17, 0), c + Eigen::Vector2d(0, 0.17), c + Eigen::Vector2d(-0.17, 0),
                   c + Eigen::Vector2d(0, -0.17)};
    m.height_m = 0.55;
    out.push_back(std::move(m));
  }
  for (const JerseyBlock& j : track.jersey_blocks()) {
    Mesh m;
    add_box(m, j.centre, j.heading_rad, j.length_m - 0.04, j.width_m, 0.0, 0.25, kConcrete);
    add_box(m, j.centre, j.heading_rad, j.length_m - 0.04, j.width_m * 0.75, 0.25, 0.8, kConcrete, 0.45 / 0.75 + 0.25);
    finish_mesh(m);
    const Eigen::Vector2d f(std::cos(j.heading_rad), std::sin(j.heading_rad)), l(-f.y(), f.x());
    const double hl = j.length_m / 2, hw = j.width_m / 2;
    m.footprint = {j.centre + f * hl + l * hw, j.centre - f * hl + l * hw, j.centre - f * hl - l * hw,
                   j.centre + f * hl - l * hw};
    m.height_m = 0.8;
    out.push_back(std::move(m));
  }
  return out;
}

std::vector<Mesh> build_dynamic_meshes(const SceneState& scene, const Bgr& lead_bgr) {
  std::vector<Mesh> out;
  for (const auto& b : scene.barriers) {
    Mesh m;
    add_barrier(m, b);
    finish_mesh(m);
    out.push_back(std::move(m));
  }
  for (const Pose2& t : scene.triangles) {
    Mesh m;
    add_triangle(m, t);
    finish_mesh(m);
    out.push_back(std::move(m));
  }
  if (scene.lead) {
    Mesh m;
    add_lead(m, *scene.lead, lead_bgr, scene.lead_braking);
    finish_mesh(m);
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace sp::sim
