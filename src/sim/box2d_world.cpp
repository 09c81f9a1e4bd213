// The Box2D world adapter: with its laser index (laser_index.cpp), the only code that includes Box2D. It
// converts double ↔ float at the boundary and keeps Box2D's polygon skin out of
// every number the rest of the library sees:
//  - contact fixtures of polygons are inset by b2_polygonRadius along their
//    boundary edges, so the skinned shape Box2D collides with lies inside the
//    exact polygon (a contact then means exact clearance ≤ 0, never > 0);
//  - the laser casts against separate exact-geometry fixtures that collide with
//    nothing, and each hit is recomputed in double on the exact shape.
#include "sim/box2d_world.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/validation.hpp"
#include "geometry/geometry_kernel.hpp"
#include "sim/exact_shapes.hpp"
#include "sim/laser_index.hpp"
#include "sim/world_limits.hpp"

namespace hyperspring::detail {

namespace {

using namespace exact;  // NOLINT: the adapter's own exact-shape helpers

// Collision categories (Box2D filter bits).

constexpr std::uint16_t kObstacleBit = 0x0001;
constexpr std::uint16_t kRobotBit = 0x0002;
constexpr std::uint16_t kObjectBit = 0x0004;
constexpr std::uint16_t kLaserBit = 0x0008;
constexpr std::uint16_t kMoverBit = 0x0010;  // kinematic movers: push robots and the object only

// Fixture user data: (index << 2) | kind.
constexpr std::uintptr_t kKindMover = 0;        // a mover (its index), in either world
constexpr std::uintptr_t kKindContact = 1;      // contact-only obstacle piece (inset)
constexpr std::uintptr_t kKindLaserPiece = 2;   // exact polygon piece, laser only
constexpr std::uintptr_t kKindLaserCircle = 3;  // exact obstacle circle, laser only

b2Vec2 to_b2(const Vector2d& v) { return b2Vec2(static_cast<float>(v.x()), static_cast<float>(v.y())); }
Vector2d from_b2(const b2Vec2& v) { return Vector2d(static_cast<double>(v.x), static_cast<double>(v.y)); }

// b2PolygonShape::Set asserts when float rounding leaves fewer than 3 vertices after
// its welding (closer than linearSlop/2) or a near-zero area; reject that first.
void check_float_polygon(const b2Vec2* pts, std::size_t n) {
  std::vector<b2Vec2> kept;
  for (std::size_t i = 0; i < n; ++i) {
    bool unique = true;
    for (const b2Vec2& k : kept) unique = unique && b2DistanceSquared(k, pts[i]) >= 0.25f * b2_linearSlop * b2_linearSlop;
    if (unique) kept.push_back(pts[i]);
  }
  double area = 0.0;  // shoelace about kept[0], in double
  for (std::size_t i = 1; i + 1 < kept.size(); ++i) {
    const auto d = [](float a, float b) { return static_cast<double>(a) - static_cast<double>(b); };
    const double ax = d(kept[i].x, kept[0].x), ay = d(kept[i].y, kept[0].y);
    const double bx = d(kept[i + 1].x, kept[0].x), by = d(kept[i + 1].y, kept[0].y);
    area += 0.5 * (ax * by - ay * bx);
  }
  if (kept.size() < 3 || !(area > 2e-7))
    throw std::invalid_argument("an obstacle polygon near (" + std::to_string(pts[0].x) + ", " +
                                std::to_string(pts[0].y) + ") m from the physics origin is too small or thin for "
                                "the physics (float32: vertices > 2.5 mm apart, area > 2e-7 m^2)");
}

}  // namespace

struct Box2dWorld::Impl : public b2ContactListener {
  b2World world{b2Vec2(0.0f, 0.0f)};  // top view: no gravity in the plane
  b2Body* obstacles = nullptr;
  // The laser's own world: only the exact obstacle shapes, never stepped. Ray casts
  // then walk a tree without robots, object or contact pieces, and the physics
  // broad phase never sees the laser shapes.
  b2World laser_world{b2Vec2(0.0f, 0.0f)};
  b2Body* laser_body = nullptr;
  b2Body* object = nullptr;
  std::array<b2Body*, 2> robots{{nullptr, nullptr}};
  std::array<b2RevoluteJoint*, 2> joints{{nullptr, nullptr}};
  std::vector<std::vector<Vector2d>> laser_pieces;  // exact polygon pieces (≤ 8 vertices), double
  std::vector<Circle> laser_circles;
  std::vector<b2Fixture*> laser_statics;  // the laser world's obstacle fixtures, in creation order
  mutable LaserIndex laser_index;         // built at the first cast (and again after add_circle)
  ContactCounts counts;
  struct Mover {
    MoverShape shape;
    b2Body* body = nullptr;   // kinematic, in the physics world
    b2Body* laser = nullptr;  // in the laser world, placed at `pose` after each step
    Pose2 pose = Pose2::Zero();  // exact, double
  };
  std::vector<Mover> movers;
  std::vector<MoverContact> mover_contacts;
  // Re-centring (float precision for map coordinates of 1e5–5e6 m): Box2D's (0, 0) is
  // the world point `origin`, and its angles are the world's minus `angle0` (a multiple
  // of 2π). Both are zero for a start within kRecentreBeyond of (0, 0) and |θ| ≤ π, and
  // then no arithmetic is added (results bit-identical to no re-centring).
  Vector2d origin = Vector2d::Zero();
  bool recentred = false;
  double angle0 = 0.0;

  b2Vec2 to_local(const Vector2d& p) const;
  Vector2d to_world(const b2Vec2& p) const { return recentred ? Vector2d(from_b2(p) + origin) : from_b2(p); }
  double world_angle(float a) const { return angle0 != 0.0 ? static_cast<double>(a) + angle0 : static_cast<double>(a); }

  void add_polygon(const ConvexPolygon& polygon);
  void add_circle(const Circle& circle);
  void add_mover(const MoverShape& shape);
  void place_laser_mover(Mover& m);
  void mover_contact(b2Contact* contact, bool a_is_mover);
  double ray_mover(std::size_t index, const Vector2d& o, const Vector2d& d, double max_range) const;
  double hit_distance(b2Fixture* fixture, float fraction, const Vector2d& o, const Vector2d& d,
                      double max_range) const;
  double tree_cast(const b2Vec2& a, const b2Vec2& b, const Vector2d& o, const Vector2d& d, double max_range) const;

  // b2ContactListener
  void BeginContact(b2Contact* contact) override {
    const std::uint16_t a = contact->GetFixtureA()->GetFilterData().categoryBits;
    const std::uint16_t b = contact->GetFixtureB()->GetFilterData().categoryBits;
    const auto pair = [&](std::uint16_t x, std::uint16_t y) { return (a == x && b == y) || (a == y && b == x); };
    if (pair(kObjectBit, kObstacleBit)) ++counts.object_obstacle;
    else if (pair(kRobotBit, kObstacleBit)) ++counts.robot_obstacle;
    else if (pair(kObjectBit, kRobotBit)) ++counts.object_robot;
    else if (pair(kRobotBit, kRobotBit)) ++counts.robot_robot;
    else if (a == kMoverBit || b == kMoverBit) mover_contact(contact, a == kMoverBit);
  }
};

b2Vec2 Box2dWorld::Impl::to_local(const Vector2d& p) const {
  const Vector2d q = recentred ? Vector2d(p - origin) : p;
  if (!(std::abs(q.x()) <= kPhysicsExtent && std::abs(q.y()) <= kPhysicsExtent))
    throw std::invalid_argument("the point (" + format_value(p.x()) + ", " + format_value(p.y()) +
                                ") m is more than " + format_value(kPhysicsExtent) +
                                " m from the object's start: outside the physics world (float32 precision; "
                                "docs/reliability.md, Limits)");
  return to_b2(q);
}

void Box2dWorld::Impl::add_polygon(const ConvexPolygon& polygon) {
  const Eigen::Index n = polygon.vertices.rows();
  std::vector<Vector2d> all(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) all[static_cast<std::size_t>(i)] = polygon.vertices.row(i).transpose();
  // Fan from vertex 0 into pieces of ≤ b2_maxPolygonVertices vertices: piece
  // (v0, v_k, ..., v_{k+m}) shares the edges v0–v_k and v0–v_{k+m} with its neighbours.
  const std::size_t max_v = b2_maxPolygonVertices;
  std::size_t k = 1;
  while (k + 1 < all.size()) {
    const std::size_t last = std::min(all.size() - 1, k + max_v - 2);
    std::vector<Vector2d> piece;
    piece.push_back(all[0]);
    for (std::size_t j = k; j <= last; ++j) piece.push_back(all[j]);
    // Which edges of the piece lie on the polygon's boundary (inset those only).
    const std::size_t m = piece.size();
    std::vector<double> offset(m, static_cast<double>(b2_polygonRadius));
    if (k != 1) offset[0] = 0.0;                       // v0 → v_k is an interior fan edge
    if (last != all.size() - 1) offset[m - 1] = 0.0;   // v_last → v0 is interior
    std::vector<Vector2d> contact = inset_polygon(piece, offset);
    const double min_edge = 2.0 * static_cast<double>(b2_linearSlop);
    if (contact.empty() || !strictly_convex_ccw(contact, min_edge)) {
      // Too thin to inset: collide with the exact shape (the skin then adds ~1 cm).
      contact = piece;
    }
    for (int pass = 0; pass < 2; ++pass) {
      const std::vector<Vector2d>& verts = pass == 0 ? contact : piece;
      b2Vec2 pts[b2_maxPolygonVertices];
      for (std::size_t j = 0; j < verts.size(); ++j) pts[j] = to_local(verts[j]);
      check_float_polygon(pts, verts.size());
      b2PolygonShape shape;
      shape.Set(pts, static_cast<int32>(verts.size()));
      b2FixtureDef fd;
      fd.shape = &shape;
      fd.friction = 0.3f;
      if (pass == 0) {
        fd.filter.categoryBits = kObstacleBit;
        fd.filter.maskBits = kRobotBit | kObjectBit;
        fd.userData.pointer = (static_cast<std::uintptr_t>(laser_pieces.size()) << 2) | kKindContact;
        obstacles->CreateFixture(&fd);
      } else {
        fd.filter.categoryBits = kLaserBit;
        fd.filter.maskBits = 0;  // collides with nothing; found only by ray casts
        fd.userData.pointer = (static_cast<std::uintptr_t>(laser_pieces.size()) << 2) | kKindLaserPiece;
        laser_statics.push_back(laser_body->CreateFixture(&fd));
      }
    }
    laser_pieces.push_back(piece);
    k = last;
  }
}

void Box2dWorld::Impl::add_circle(const Circle& circle) {
  b2CircleShape shape;  // circles have no skin: m_radius is the exact radius
  shape.m_p = to_local(circle.center);
  shape.m_radius = static_cast<float>(circle.radius);
  b2FixtureDef fd;
  fd.shape = &shape;
  fd.friction = 0.3f;
  fd.filter.categoryBits = kObstacleBit;
  fd.filter.maskBits = kRobotBit | kObjectBit;
  fd.userData.pointer = (static_cast<std::uintptr_t>(laser_circles.size()) << 2) | kKindContact;
  obstacles->CreateFixture(&fd);
  fd.filter.categoryBits = kLaserBit;
  fd.filter.maskBits = 0;
  fd.userData.pointer = (static_cast<std::uintptr_t>(laser_circles.size()) << 2) | kKindLaserCircle;
  laser_statics.push_back(laser_body->CreateFixture(&fd));
  laser_circles.push_back(circle);
  laser_index.invalidate();
}

void Box2dWorld::add_circle(const Circle& circle) { impl_->add_circle(circle); }

Box2dWorld::Box2dWorld(const WorldConfig& c) : impl_(std::make_unique<Impl>()) {
  Impl& w = *impl_;
  w.world.SetAllowSleeping(false);
  w.world.SetContactListener(&w);

  check_physics_config(c);
  const Vector2d start = c.object_pose.head<2>();
  if (std::abs(start.x()) > kRecentreBeyond || std::abs(start.y()) > kRecentreBeyond) {
    w.origin = Vector2d(std::round(start.x()), std::round(start.y()));
    w.recentred = true;
  }
  const double heading = std::remainder(c.object_pose.z(), 2.0 * kPi);  // exact; == θ for |θ| ≤ π
  w.angle0 = c.object_pose.z() - heading;

  b2BodyDef ground;
  ground.type = b2_staticBody;
  w.obstacles = w.world.CreateBody(&ground);
  w.laser_body = w.laser_world.CreateBody(&ground);
  for (const ConvexPolygon& p : c.obstacles.polygons) w.add_polygon(p);
  for (const Circle& circle : c.obstacles.circles) w.add_circle(circle);

  // The object: a dynamic box inset by the skin, with the exact rectangle's mass and inertia.
  b2BodyDef od;
  od.type = b2_dynamicBody;
  od.position = w.to_local(c.object_pose.head<2>());
  od.angle = static_cast<float>(heading);
  w.object = w.world.CreateBody(&od);
  {
    const float r = b2_polygonRadius;
    const float hx = std::max(static_cast<float>(c.object_length / 2.0) - r, 0.5f * static_cast<float>(c.object_length / 2.0));
    const float hy = std::max(static_cast<float>(c.object_width / 2.0) - r, 0.5f * static_cast<float>(c.object_width / 2.0));
    b2PolygonShape box;
    box.SetAsBox(hx, hy);
    b2FixtureDef fd;
    fd.shape = &box;
    fd.density = 1.0f;
    fd.friction = 0.3f;
    fd.filter.categoryBits = kObjectBit;
    fd.filter.maskBits = kObstacleBit | kMoverBit;  // never its own robots
    w.object->CreateFixture(&fd);
    b2MassData md;
    md.mass = static_cast<float>(c.object_mass);
    md.center = b2Vec2(0.0f, 0.0f);
    md.I = static_cast<float>(c.object_mass * (c.object_length * c.object_length + c.object_width * c.object_width) / 12.0);
    w.object->SetMassData(&md);
  }

  const std::array<double, 2> supports{{c.s1, c.s2}};
  const Vector2d u(std::cos(c.object_pose.z()), std::sin(c.object_pose.z()));
  for (int i = 0; i < 2; ++i) {
    const Vector2d p = c.object_pose.head<2>() + supports[static_cast<std::size_t>(i)] * u;
    b2BodyDef rd;
    rd.type = b2_dynamicBody;
    rd.position = w.to_local(p);
    rd.angle = static_cast<float>(heading);
    // Omnidirectional: the object turns on the revolute joint, the robot does not. A wheeled
    // model turns the robot itself (angular velocity set per step); the joint still lets it.
    rd.fixedRotation = c.robot_fixed_rotation;
    b2Body* robot = w.world.CreateBody(&rd);
    b2CircleShape disc;
    disc.m_radius = static_cast<float>(c.robot_radius);
    b2FixtureDef fd;
    fd.shape = &disc;
    fd.density = static_cast<float>(c.robot_mass / (kPi * c.robot_radius * c.robot_radius));
    fd.friction = 0.3f;
    fd.filter.categoryBits = kRobotBit;
    fd.filter.maskBits = kObstacleBit | kRobotBit | kMoverBit;  // never the object
    robot->CreateFixture(&fd);
    w.robots[static_cast<std::size_t>(i)] = robot;

    b2RevoluteJointDef jd;
    jd.Initialize(w.object, robot, w.to_local(p));
    jd.collideConnected = false;
    w.joints[static_cast<std::size_t>(i)] = static_cast<b2RevoluteJoint*>(w.world.CreateJoint(&jd));
  }
  for (const MoverShape& m : c.movers) w.add_mover(m);
}

Box2dWorld::~Box2dWorld() = default;

void Box2dWorld::set_robot_velocity(int robot, const Vector2d& v) {
  impl_->robots.at(static_cast<std::size_t>(robot))->SetLinearVelocity(to_b2(v));
}

void Box2dWorld::set_robot_velocity(int robot, const Vector2d& v, double angular_velocity) {
  b2Body* body = impl_->robots.at(static_cast<std::size_t>(robot));
  body->SetLinearVelocity(to_b2(v));
  body->SetAngularVelocity(static_cast<float>(angular_velocity));
}

double Box2dWorld::robot_angle(int robot) const {
  return impl_->world_angle(impl_->robots.at(static_cast<std::size_t>(robot))->GetAngle());
}

double Box2dWorld::robot_angular_velocity(int robot) const {
  return static_cast<double>(impl_->robots.at(static_cast<std::size_t>(robot))->GetAngularVelocity());
}

Vector2d Box2dWorld::robot_position(int robot) const {
  return impl_->to_world(impl_->robots.at(static_cast<std::size_t>(robot))->GetPosition());
}

Vector2d Box2dWorld::robot_velocity(int robot) const {
  return from_b2(impl_->robots.at(static_cast<std::size_t>(robot))->GetLinearVelocity());
}

Pose2 Box2dWorld::object_pose() const {
  const Vector2d p = impl_->to_world(impl_->object->GetPosition());
  return Pose2(p.x(), p.y(), impl_->world_angle(impl_->object->GetAngle()));
}

void Box2dWorld::step(double dt, int velocity_iterations, int position_iterations) {
  impl_->world.Step(static_cast<float>(dt), velocity_iterations, position_iterations);
  for (Impl::Mover& m : impl_->movers) impl_->place_laser_mover(m);
}

double Box2dWorld::joint_force(int robot, double inv_dt) const {
  const b2RevoluteJoint* j = impl_->joints.at(static_cast<std::size_t>(robot));
  if (j == nullptr) return 0.0;
  return static_cast<double>(j->GetReactionForce(static_cast<float>(inv_dt)).Length());
}

void Box2dWorld::detach() {
  for (b2RevoluteJoint*& j : impl_->joints) {
    if (j != nullptr) impl_->world.DestroyJoint(j);
    j = nullptr;
  }
}

bool Box2dWorld::attached() const { return impl_->joints[0] != nullptr; }

// What the laser callback makes of a fixture Box2D's float test hit at `fraction`: the hit
// recomputed in double on the exact shape, or Box2D's float answer for a grazing ray that the
// double test missed.
double Box2dWorld::Impl::hit_distance(b2Fixture* fixture, float fraction, const Vector2d& o, const Vector2d& d,
                                      double max_range) const {
  const std::uintptr_t u = fixture->GetUserData().pointer;
  const std::uintptr_t kind = u & 3u;
  const std::size_t index = static_cast<std::size_t>(u >> 2);
  double t = std::numeric_limits<double>::infinity();
  if (kind == kKindLaserPiece) t = ray_polygon(laser_pieces[index], o, d, max_range);
  else if (kind == kKindLaserCircle) t = ray_circle(laser_circles[index], o, d, max_range);
  else if (kind == kKindMover) t = ray_mover(index, o, d, max_range);
  if (!std::isfinite(t)) t = static_cast<double>(fraction) * max_range;
  return t;
}

double Box2dWorld::ray_cast(const Vector2d& origin, const Vector2d& direction, double max_range) const {
  const Impl& w = *impl_;
  const b2Vec2 a = w.to_local(origin), b = w.to_local(origin + max_range * direction);
  if (!((b - a).LengthSquared() > 0.0f)) return std::numeric_limits<double>::infinity();  // shorter than float resolution
  // Box2D's tree is as quick for a handful of fixtures (a room's walls); the index pays from many
  // (a map's boxes: benchmarks/laser_cast_timer.cpp).
  if (w.laser_statics.size() < LaserIndex::kWorthFrom) return w.tree_cast(a, b, origin, direction, max_range);
  if (!w.laser_index.built()) {
    std::vector<b2Fixture*> movers;
    for (const Impl::Mover& m : w.movers) movers.push_back(m.laser->GetFixtureList());
    w.laser_index.build(w.laser_statics, movers);
  }
  double best = 0.0;
  const LaserIndex::HitDistance hit = [&](b2Fixture* f, float fraction) {
    return w.hit_distance(f, fraction, origin, direction, max_range);
  };
  if (!w.laser_index.cast(a, b, max_range, hit, &best)) return w.tree_cast(a, b, origin, direction, max_range);
  return best <= max_range ? best : std::numeric_limits<double>::infinity();
}

double Box2dWorld::ray_cast_tree(const Vector2d& origin, const Vector2d& direction, double max_range) const {
  const b2Vec2 a = impl_->to_local(origin), b = impl_->to_local(origin + max_range * direction);
  if (!((b - a).LengthSquared() > 0.0f)) return std::numeric_limits<double>::infinity();
  return impl_->tree_cast(a, b, origin, direction, max_range);
}

double Box2dWorld::Impl::tree_cast(const b2Vec2& a, const b2Vec2& b, const Vector2d& o, const Vector2d& d,
                                   double max_range) const {
  struct Callback : public b2RayCastCallback {
    const Impl* w = nullptr;
    Vector2d o, d;
    double max_range = 0.0;
    double best = std::numeric_limits<double>::infinity();
    float ReportFixture(b2Fixture* fixture, const b2Vec2& /*point*/, const b2Vec2& /*normal*/, float fraction) override {
      if ((fixture->GetUserData().pointer & 3u) == kKindContact) return -1.0f;  // not in the laser world; ignore
      best = std::min(best, w->hit_distance(fixture, fraction, o, d, max_range));
      return fraction;  // clip: only closer fixtures are reported from now on
    }
  } cb;
  cb.w = this;
  cb.o = o;
  cb.d = d;
  cb.max_range = max_range;
  laser_world.RayCast(&cb, a, b);
  return cb.best <= max_range ? cb.best : std::numeric_limits<double>::infinity();
}

std::array<std::size_t, 2> Box2dWorld::ray_cast_counts() const {
  return {{impl_->laser_index.answered(), impl_->laser_index.deferred()}};
}

const ContactCounts& Box2dWorld::contacts() const { return impl_->counts; }

// ---- movers ----

void Box2dWorld::Impl::add_mover(const MoverShape& shape) {
  Mover m;
  m.shape = shape;
  m.pose = shape.pose;
  b2BodyDef bd;
  bd.type = b2_kinematicBody;
  bd.position = to_local(shape.pose.head<2>());
  bd.angle = static_cast<float>(shape.pose.z() - angle0);
  m.body = world.CreateBody(&bd);
  m.laser = laser_world.CreateBody(&bd);
  b2CircleShape disc;
  disc.m_radius = static_cast<float>(shape.radius);
  b2PolygonShape box;  // exact size: the skin adds ~1 cm to what Box2D collides with (conservative)
  box.SetAsBox(static_cast<float>(shape.length / 2.0), static_cast<float>(shape.width / 2.0));
  b2FixtureDef fd;
  fd.shape = shape.disc ? static_cast<const b2Shape*>(&disc) : static_cast<const b2Shape*>(&box);
  fd.friction = 0.3f;
  fd.userData.pointer = (static_cast<std::uintptr_t>(movers.size()) << 2) | kKindMover;
  fd.filter.categoryBits = kMoverBit;
  fd.filter.maskBits = kRobotBit | kObjectBit;
  m.body->CreateFixture(&fd);
  fd.filter.categoryBits = kLaserBit;
  fd.filter.maskBits = 0;
  m.laser->CreateFixture(&fd);
  movers.push_back(m);
}

void Box2dWorld::Impl::place_laser_mover(Mover& m) {
  m.laser->SetTransform(to_local(m.pose.head<2>()), static_cast<float>(m.pose.z() - angle0));
}

void Box2dWorld::Impl::mover_contact(b2Contact* contact, bool a_is_mover) {
  b2Fixture* mf = a_is_mover ? contact->GetFixtureA() : contact->GetFixtureB();
  b2Fixture* of = a_is_mover ? contact->GetFixtureB() : contact->GetFixtureA();
  MoverContact c;
  c.mover = static_cast<int>(mf->GetUserData().pointer >> 2);
  const b2Body* body = of->GetBody();
  c.body = body == robots[0] ? 0 : body == robots[1] ? 1 : -1;
  b2WorldManifold wm;
  contact->GetWorldManifold(&wm);
  // Box2D's normal points from fixture A to B: make it the formation's towards the mover.
  const Vector2d n = from_b2(wm.normal);
  c.normal = a_is_mover ? Vector2d(-n) : n;
  if (c.normal.norm() < 0.5) c.normal = Vector2d::UnitX();
  const b2Vec2 p = contact->GetManifold()->pointCount > 0 ? wm.points[0] : body->GetPosition();
  c.point = to_world(p);
  c.formation_velocity = from_b2(body->GetLinearVelocityFromWorldPoint(p));
  c.mover_velocity = from_b2(mf->GetBody()->GetLinearVelocity());
  mover_contacts.push_back(c);
}

double Box2dWorld::Impl::ray_mover(std::size_t index, const Vector2d& o, const Vector2d& d, double max_range) const {
  const Mover& m = movers[index];
  if (m.shape.disc) return ray_circle(Circle{m.pose.head<2>(), m.shape.radius}, o, d, max_range);
  const ConvexPolygon box = make_box(m.pose.head<2>(), m.shape.length, m.shape.width, m.pose.z());
  std::vector<Vector2d> v(static_cast<std::size_t>(box.vertices.rows()));
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = box.vertices.row(static_cast<Eigen::Index>(i)).transpose();
  return ray_polygon(v, o, d, max_range);
}

void Box2dWorld::move_mover(std::size_t mover, const Pose2& next, double dt) {
  Impl::Mover& m = impl_->movers.at(mover);
  const Vector2d now = impl_->to_world(m.body->GetPosition());  // Box2D's float position: no drift from it
  m.body->SetLinearVelocity(to_b2((next.head<2>() - now) / dt));
  const double turn = wrap_angle(next.z() - impl_->world_angle(m.body->GetAngle()));
  m.body->SetAngularVelocity(static_cast<float>(turn / dt));
  m.pose = next;
}

std::vector<MoverContact> Box2dWorld::take_mover_contacts() {
  std::vector<MoverContact> out;
  out.swap(impl_->mover_contacts);
  return out;
}

}  // namespace hyperspring::detail
