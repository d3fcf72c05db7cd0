#include "track_sim/world.h"
#include "common/fnv1a.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "common/units.h"

namespace sp::sim {
namespace {

constexpr double kConeRadius_m = 0.15;
constexpr double kTriangleSide_m = 0.7;
constexpr double kLeadLength_m = 4.2;
constexpr double kLeadWidth_m = 1.8;
constexpr double kLeadAccel_mps2 = 1.5;
constexpr double kArmWidth_m = 0.12;
constexpr double kPivotClearance_m = 0.4;  ///< barrier post stands this far off the asphalt
/// obstacle_ahead's rays sweep the car's width no farther apart than this: under the smallest
/// object's width (a cone, 2 x kConeRadius_m), so nothing in the car's path slips between them.
constexpr double kMaxRaySpacing_m = 0.25;

b2Vec2 to_b2(const Eigen::Vector2d& v) { return {static_cast<float>(v.x()), static_cast<float>(v.y())}; }
Eigen::Vector2d to_eigen(const b2Vec2& v) { return {v.x, v.y}; }
double wrap_angle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

}  // namespace

std::string object_name(ObjectKind kind, int id) {
  switch (kind) {
    case ObjectKind::Ego: return "ego";
    case ObjectKind::Cone: return "cone#" + std::to_string(id);
    case ObjectKind::Jersey: return "jersey#" + std::to_string(id);
    case ObjectKind::BarrierArm: return "barrier_arm#" + std::to_string(id);
    case ObjectKind::Triangle: return "triangle#" + std::to_string(id);
    case ObjectKind::LeadVehicle: return "lead_vehicle";
  }
  return "unknown";
}

// Records contacts that begin between the ego and anything else.
class World::ContactRecorder : public b2ContactListener {
 public:
  explicit ContactRecorder(const World& w) : world_(w) {}
  void BeginContact(b2Contact* contact) override {
    const auto a = contact->GetFixtureA()->GetBody()->GetUserData().pointer;
    const auto b = contact->GetFixtureB()->GetBody()->GetUserData().pointer;
    const auto& ta = world_.tags_.at(a);
    const auto& tb = world_.tags_.at(b);
    if (ta.first == ObjectKind::Ego && tb.first != ObjectKind::Ego) {
      began.push_back({tb.first, object_name(tb.first, tb.second)});
    } else if (tb.first == ObjectKind::Ego && ta.first != ObjectKind::Ego) {
      began.push_back({ta.first, object_name(ta.first, ta.second)});
    }
  }
  std::vector<Contact> began;

 private:
  const World& world_;
};

World::World(const Track& track, const VehicleParams& params)
    : track_(track),
      params_(params),
      world_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))),
      recorder_(std::make_unique<ContactRecorder>(*this)),
      powertrain_(params) {
  world_->SetContactListener(recorder_.get());

  // Ego: a dynamic box whose velocity the tyre model sets every step.
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.bullet = true;
  ego_ = world_->CreateBody(&def);
  b2PolygonShape box;
  box.SetAsBox(static_cast<float>(params_.length_m / 2), static_cast<float>(params_.width_m / 2));
  b2FixtureDef fd;
  fd.shape = &box;
  fd.density = static_cast<float>(params_.mass_kg / (params_.length_m * params_.width_m));
  fd.friction = 0.6f;
  ego_->CreateFixture(&fd);
  tag(ego_, ObjectKind::Ego, 0);

  int id = 0;
  for (const Eigen::Vector2d& c : track_.cones()) {
    b2BodyDef cd;
    cd.position = to_b2(c);
    b2Body* body = world_->CreateBody(&cd);
    b2CircleShape circle;
    circle.m_radius = static_cast<float>(kConeRadius_m);
    body->CreateFixture(&circle, 0.0f);
    tag(body, ObjectKind::Cone, id++);
  }
  id = 0;
  for (const JerseyBlock& j : track_.jersey_blocks())
    make_static_box(j.centre, j.heading_rad, j.length_m, j.width_m, ObjectKind::Jersey, id++);

  id = 0;
  for (const BarrierSpec& b : track_.spec().barriers) {
    Barrier bar;
    const double sign = b.pivot_side == Side::Left ? 1.0 : -1.0;
    const RoadBounds rb = track_.road_bounds(b.s_m);
    const double edge = sign > 0 ? rb.left_m : rb.right_m;
    bar.pivot = track_.point_at(b.s_m, edge + sign * kPivotClearance_m);
    const double heading = track_.centreline().heading_at(b.s_m);
    bar.closed_angle = heading - sign * kPi / 2;  // pointing across the road
    bar.open_angle = heading;                      // swung away along the road
    bar.length_m = rb.left_m - rb.right_m + 2 * kPivotClearance_m;
    bar.rate_rps = (kPi / 2) / b.swing_time_s;
    b2BodyDef bd;
    bd.type = b2_kinematicBody;
    bd.position = to_b2(bar.pivot);
    bd.angle = static_cast<float>(bar.open_angle);
    bar.body = world_->CreateBody(&bd);
    b2PolygonShape arm;
    arm.SetAsBox(static_cast<float>(bar.length_m / 2), static_cast<float>(kArmWidth_m / 2),
                 b2Vec2(static_cast<float>(bar.length_m / 2), 0.0f), 0.0f);
    bar.body->CreateFixture(&arm, 0.0f);
    tag(bar.body, ObjectKind::BarrierArm, id++);
    barriers_.push_back(bar);
  }
  for (const TriangleSpec& t : track_.spec().triangles) {
    TriangleSlot slot;
    slot.pos = track_.point_at(t.s_m, t.lateral_m);
    slot.heading = track_.centreline().heading_at(t.s_m);
    triangles_.push_back(slot);
  }
  reset_ego(0.0, 0.0, 0.0);
}

World::~World() {
  world_->SetContactListener(nullptr);
}

void World::tag(b2Body* body, ObjectKind kind, int id) {
  body->GetUserData().pointer = tags_.size();
  tags_.emplace_back(kind, id);
}

b2Body* World::make_static_box(const Eigen::Vector2d& c, double heading, double len, double wid,
                               ObjectKind kind, int id) {
  b2BodyDef bd;
  bd.position = to_b2(c);
  bd.angle = static_cast<float>(heading);
  b2Body* body = world_->CreateBody(&bd);
  b2PolygonShape box;
  box.SetAsBox(static_cast<float>(len / 2), static_cast<float>(wid / 2));
  body->CreateFixture(&box, 0.0f);
  tag(body, kind, id);
  return body;
}

void World::reset_ego(double s_m, double lateral_m, double yaw_offset_rad, double speed_mps) {
  const Eigen::Vector2d p = track_.point_at(s_m, lateral_m);
  const double h = track_.lane_heading_rad(s_m) + yaw_offset_rad;
  ego_->SetTransform(to_b2(p), static_cast<float>(h));
  ego_->SetLinearVelocity(to_b2(speed_mps * Eigen::Vector2d(std::cos(h), std::sin(h))));
  ego_->SetAngularVelocity(0.0f);
  ego_->SetAwake(true);
  powertrain_.reset();
  curvature_1pm_ = 0.0;
  accel_mps2_ = 0.0;
  ego_s_m_ = track_.centreline().wrap(s_m);
}

std::vector<Contact> World::step(const ActuatorCommand& cmd, double dt_s) {
  recorder_->began.clear();
  if (!(dt_s > 0)) return {};
  const double h = ego_->GetAngle();
  const Eigen::Vector2d fwd(std::cos(h), std::sin(h));
  const double v_before = to_eigen(ego_->GetLinearVelocity()).dot(fwd);
  step_ego(cmd, dt_s);
  step_barriers(dt_s);
  step_lead(dt_s);
  world_->Step(static_cast<float>(dt_s), 8, 3);
  const double h2 = ego_->GetAngle();
  const double v_after =
      to_eigen(ego_->GetLinearVelocity()).dot(Eigen::Vector2d(std::cos(h2), std::sin(h2)));
  accel_mps2_ = (v_after - v_before) / dt_s;
  ego_s_m_ = track_.centreline().project(to_eigen(ego_->GetPosition()), ego_s_m_, 6.0).s_m;
  return recorder_->began;
}

void World::step_ego(const ActuatorCommand& cmd, double dt_s) {
  const double h = ego_->GetAngle();
  const Eigen::Vector2d fwd(std::cos(h), std::sin(h));
  const Eigen::Vector2d left(-std::sin(h), std::cos(h));
  const Eigen::Vector2d v = to_eigen(ego_->GetLinearVelocity());
  const double v_fwd = v.dot(fwd);
  const double v_lat = v.dot(left);

  const double a_drive = powertrain_.step(cmd.accel_mps2, dt_s);
  const double resist = powertrain_.resistance_mps2(v_fwd);
  double v_new = v_fwd + (a_drive - (v_fwd >= 0 ? resist : -resist)) * dt_s;
  // Brakes and resistance stop the car; they never drive it backwards (no reverse gear).
  if (v_fwd >= 0 && v_new < 0) v_new = 0.0;
  if (v_fwd < 0) v_new = std::min(0.0, v_fwd + params_.max_brake_mps2 * dt_s);

  // Steering: curvature follows the request under the steering-rate and angle limits.
  const double kappa_max = params_.max_curvature_1pm();
  const double kappa_rate = params_.steer_rate_rps / params_.wheelbase_m;
  if (std::isfinite(cmd.curvature_1pm)) {
    const double want = std::clamp(cmd.curvature_1pm, -kappa_max, kappa_max);
    curvature_1pm_ += std::clamp(want - curvature_1pm_, -kappa_rate * dt_s, kappa_rate * dt_s);
  }
  const double v_lat_new = v_lat * (1.0 - params_.tyre_lateral_grip);
  ego_->SetLinearVelocity(to_b2(v_new * fwd + v_lat_new * left));
  ego_->SetAngularVelocity(static_cast<float>(v_new * curvature_1pm_));
}

void World::step_barriers(double dt_s) {
  for (Barrier& b : barriers_) {
    const double target = b.closed_angle + b.target_open * (b.open_angle - b.closed_angle);
    const double err = wrap_angle(target - b.body->GetAngle());
    const double w = std::clamp(err / dt_s, -b.rate_rps, b.rate_rps);
    b.body->SetAngularVelocity(static_cast<float>(std::abs(err) < 1e-4 ? 0.0 : w));
  }
}

void World::step_lead(double dt_s) {
  if (!lead_) return;
  const Eigen::Vector2d p = to_eigen(lead_->GetPosition());
  lead_s_m_ = track_.centreline().project(p, lead_s_m_, 6.0).s_m;
  const double h = lead_->GetAngle();
  const double v = to_eigen(lead_->GetLinearVelocity()).dot(Eigen::Vector2d(std::cos(h), std::sin(h)));
  const double v_new =
      std::max(0.0, v + std::clamp(lead_target_mps_ - v, -kLeadAccel_mps2 * dt_s, kLeadAccel_mps2 * dt_s));
  const Eigen::Vector2d aim = track_.lane_point(lead_s_m_ + 4.0 + 0.5 * v_new) - p;
  const double want_h = std::atan2(aim.y(), aim.x());
  lead_->SetLinearVelocity(to_b2(v_new * Eigen::Vector2d(std::cos(h), std::sin(h))));
  lead_->SetAngularVelocity(static_cast<float>(wrap_angle(want_h - h) * std::min(3.0, 1.0 + v_new)));
}

VehicleState World::ego() const {
  VehicleState s;
  const b2Vec2 p = ego_->GetPosition();
  s.pose = {p.x, p.y, wrap_angle(ego_->GetAngle())};
  const double h = ego_->GetAngle();
  s.speed_mps = std::max(0.0, to_eigen(ego_->GetLinearVelocity()).dot(Eigen::Vector2d(std::cos(h), std::sin(h))));
  s.accel_mps2 = accel_mps2_;
  s.yaw_rate_rps = ego_->GetAngularVelocity();
  s.curvature_1pm = curvature_1pm_;
  s.steer_angle_rad = std::atan(curvature_1pm_ * params_.wheelbase_m);
  return s;
}

std::array<Eigen::Vector2d, 4> box_corners(const Eigen::Vector2d& centre, double heading_rad, double length_m,
                                           double width_m) {
  const Eigen::Vector2d f = Eigen::Vector2d(std::cos(heading_rad), std::sin(heading_rad)) * (length_m / 2);
  const Eigen::Vector2d l = Eigen::Vector2d(-std::sin(heading_rad), std::cos(heading_rad)) * (width_m / 2);
  return {centre + f + l, centre + f - l, centre - f - l, centre - f + l};
}

std::array<Eigen::Vector2d, 4> World::ego_corners() const {
  return box_corners(to_eigen(ego_->GetPosition()), ego_->GetAngle(), params_.length_m, params_.width_m);
}

void World::set_barrier_target(std::size_t index, double target_open) {
  barriers_.at(index).target_open = std::clamp(target_open, 0.0, 1.0);
}

double World::barrier_open_fraction(std::size_t index) const {
  const Barrier& b = barriers_.at(index);
  const double span = wrap_angle(b.open_angle - b.closed_angle);
  const double now = wrap_angle(b.body->GetAngle() - b.closed_angle);
  return std::clamp(now / span, 0.0, 1.0);
}

std::pair<Eigen::Vector2d, Eigen::Vector2d> World::barrier_arm(std::size_t index) const {
  const Barrier& b = barriers_.at(index);
  const double a = b.body->GetAngle();
  return {b.pivot, b.pivot + b.length_m * Eigen::Vector2d(std::cos(a), std::sin(a))};
}

void World::place_triangle(std::size_t index) {
  TriangleSlot& t = triangles_.at(index);
  if (t.body) return;
  b2BodyDef bd;
  bd.position = to_b2(t.pos);
  bd.angle = static_cast<float>(t.heading);
  t.body = world_->CreateBody(&bd);
  const float r = static_cast<float>(kTriangleSide_m / std::sqrt(3.0));
  b2Vec2 v[3];
  for (int i = 0; i < 3; ++i) {
    const double a = 2 * kPi * i / 3;
    v[i] = b2Vec2(static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a)));
  }
  b2PolygonShape tri;
  tri.Set(v, 3);
  t.body->CreateFixture(&tri, 0.0f);
  tag(t.body, ObjectKind::Triangle, static_cast<int>(index));
}

void World::remove_triangle(std::size_t index) {
  TriangleSlot& t = triangles_.at(index);
  if (!t.body) return;
  world_->DestroyBody(t.body);
  t.body = nullptr;
}

bool World::triangle_present(std::size_t index) const { return triangles_.at(index).body != nullptr; }

void World::spawn_lead(double s_m, double speed_mps) {
  despawn_lead();
  b2BodyDef bd;
  bd.type = b2_dynamicBody;
  const double h = track_.lane_heading_rad(s_m);
  bd.position = to_b2(track_.lane_point(s_m));
  bd.angle = static_cast<float>(h);
  lead_ = world_->CreateBody(&bd);
  b2PolygonShape box;
  box.SetAsBox(static_cast<float>(kLeadLength_m / 2), static_cast<float>(kLeadWidth_m / 2));
  lead_->CreateFixture(&box, static_cast<float>(1300.0 / (kLeadLength_m * kLeadWidth_m)));
  lead_->SetLinearVelocity(to_b2(speed_mps * Eigen::Vector2d(std::cos(h), std::sin(h))));
  tag(lead_, ObjectKind::LeadVehicle, 0);
  lead_s_m_ = track_.centreline().wrap(s_m);
  lead_target_mps_ = speed_mps;
}

void World::despawn_lead() {
  if (!lead_) return;
  world_->DestroyBody(lead_);
  lead_ = nullptr;
}

Pose2 World::lead_pose() const {
  if (!lead_) return {};
  return {lead_->GetPosition().x, lead_->GetPosition().y, wrap_angle(lead_->GetAngle())};
}

double World::lead_speed_mps() const {
  if (!lead_) return 0.0;
  const double h = lead_->GetAngle();
  return to_eigen(lead_->GetLinearVelocity()).dot(Eigen::Vector2d(std::cos(h), std::sin(h)));
}

namespace {

class ClosestHit : public b2RayCastCallback {
 public:
  ClosestHit(const b2Body* ego, const std::vector<const b2Body*>& ignore)
      : ego_(ego), ignore_(ignore) {}
  float ReportFixture(b2Fixture* f, const b2Vec2&, const b2Vec2&, float fraction) override {
    b2Body* body = f->GetBody();
    if (body == ego_ || std::find(ignore_.begin(), ignore_.end(), body) != ignore_.end()) return -1.0f;
    if (fraction < best) {
      best = fraction;
      hit = body;
    }
    return fraction;
  }
  float best = 2.0f;
  b2Body* hit = nullptr;

 private:
  const b2Body* ego_;
  const std::vector<const b2Body*>& ignore_;
};

}  // namespace

std::vector<World::ObstacleCircle> World::obstacles_near(const Eigen::Vector2d& centre, double range_m) const {
  std::vector<ObstacleCircle> out;
  auto add = [&](const Eigen::Vector2d& c, double r, ObjectKind k) {
    if ((c - centre).norm() - r <= range_m) out.push_back({c, r, k});
  };
  // A box or segment as circles of radius r every <= 2 r along its axis, covering its ends.
  auto chain = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b, double r, ObjectKind k) {
    const double len = (b - a).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / (1.5 * r))));
    for (int i = 0; i <= n; ++i) add(a + (b - a) * (static_cast<double>(i) / n), r, k);
  };
  for (const Eigen::Vector2d& c : track_.cones()) add(c, kConeRadius_m, ObjectKind::Cone);
  for (const JerseyBlock& j : track_.jersey_blocks()) {
    const Eigen::Vector2d axis(std::cos(j.heading_rad), std::sin(j.heading_rad));
    const double r = j.width_m / 2;
    chain(j.centre - axis * (j.length_m / 2 - r), j.centre + axis * (j.length_m / 2 - r), r, ObjectKind::Jersey);
  }
  for (std::size_t i = 0; i < barriers_.size(); ++i) {
    if (barrier_open_fraction(i) > 0.99) continue;
    const auto [a, b] = barrier_arm(i);
    chain(a, b, 0.1, ObjectKind::BarrierArm);
  }
  for (const TriangleSlot& t : triangles_)
    if (t.body != nullptr) add(t.pos, kTriangleSide_m / std::sqrt(3.0), ObjectKind::Triangle);
  if (lead_ != nullptr) {
    const Pose2 p = lead_pose();
    const Eigen::Vector2d axis(std::cos(p.yaw_rad), std::sin(p.yaw_rad));
    const Eigen::Vector2d c(p.x_m, p.y_m);
    const double r = kLeadWidth_m / 2;
    chain(c - axis * (kLeadLength_m / 2 - r), c + axis * (kLeadLength_m / 2 - r), r, ObjectKind::LeadVehicle);
  }
  std::sort(out.begin(), out.end(), [&](const ObstacleCircle& x, const ObstacleCircle& y) {
    return (x.centre - centre).squaredNorm() < (y.centre - centre).squaredNorm();
  });
  return out;
}

std::optional<ObstacleHit> World::obstacle_ahead(double range_m) const {
  constexpr double kStep_m = 5.0;
  std::vector<const b2Body*> ignore;
  for (std::size_t i = 0; i < barriers_.size(); ++i)
    if (barrier_open_fraction(i) > 0.99) ignore.push_back(barriers_[i].body);

  const VehicleState e = ego();
  const Eigen::Vector2d fwd(std::cos(e.pose.yaw_rad), std::sin(e.pose.yaw_rad));
  const Eigen::Vector2d front = Eigen::Vector2d(e.pose.x_m, e.pose.y_m) + fwd * (params_.length_m / 2);
  const PathProjection pr = track_.centreline().project(front, ego_s_m_ + params_.length_m / 2, 6.0);
  const double lat_in_lane = pr.lateral_m - track_.lane_offset_m(pr.s_m);
  const double half = params_.width_m / 2 - 0.1;
  const int rays = 1 + static_cast<int>(std::ceil(2.0 * half / kMaxRaySpacing_m));

  double travelled = 0.0;
  Eigen::Vector2d prev_c = front;
  for (double d = kStep_m; travelled < range_m; d += kStep_m) {
    const double s = pr.s_m + d;
    const Eigen::Vector2d next_c = track_.point_at(s, track_.lane_offset_m(s) + lat_in_lane);
    const Eigen::Vector2d seg = next_c - prev_c;
    const double len = seg.norm();
    const Eigen::Vector2d n = Eigen::Vector2d(-seg.y(), seg.x()) / std::max(len, 1e-9);
    double best = 2.0;
    b2Body* hit = nullptr;
    for (int i = 0; i < rays; ++i) {
      const double off = -half + 2.0 * half * i / (rays - 1);
      ClosestHit cb(ego_, ignore);
      world_->RayCast(&cb, to_b2(prev_c + off * n), to_b2(next_c + off * n));
      if (cb.hit && cb.best < best) {
        best = cb.best;
        hit = cb.hit;
      }
    }
    if (hit) {
      const auto& t = tags_.at(hit->GetUserData().pointer);
      const double dist = travelled + best * len;
      if (dist > range_m) return std::nullopt;
      return ObstacleHit{dist, t.first, object_name(t.first, t.second)};
    }
    travelled += len;
    prev_c = next_c;
  }
  return std::nullopt;
}

std::uint64_t World::state_hash() const {
  Fnv1a fnv;
  auto mix = [&fnv](float f) { fnv.add_value(f); };
  for (const b2Body* b = world_->GetBodyList(); b; b = b->GetNext()) {
    mix(b->GetPosition().x);
    mix(b->GetPosition().y);
    mix(b->GetAngle());
    mix(b->GetLinearVelocity().x);
    mix(b->GetLinearVelocity().y);
    mix(b->GetAngularVelocity());
  }
  return fnv.value();
}

}  // namespace sp::sim
