// Fault injection and the safety monitor (see safety_system.hpp).
#include "sim/safety_system.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "sim/box2d_world.hpp"
#include "sim/clearance_monitor.hpp"
#include "sim/laser_sensor.hpp"
#include "geometry/geometry_kernel.hpp"

namespace hyperspring {

const char* fault_name(FaultKind kind) {
  switch (kind) {
    case FaultKind::laser_blackout: return "laser_blackout";
    case FaultKind::laser_dropout: return "laser_dropout";
    case FaultKind::wheel_stall: return "wheel_stall";
    case FaultKind::wheel_slowdown: return "wheel_slowdown";
    case FaultKind::localization_jump: return "localization_jump";
    case FaultKind::obstacle_appears: return "obstacle_appears";
  }
  return "unknown";
}

namespace detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::uint64_t mix(std::uint64_t x) {  // splitmix64's finaliser
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

bool interval_fault(FaultKind k) {
  return k != FaultKind::localization_jump && k != FaultKind::obstacle_appears;
}

std::string text(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

// Does the segment a → b meet the box |x| ≤ hx, |y| ≤ hy? (slab test)
bool segment_hits_box(const Vector2d& a, const Vector2d& b, double hx, double hy) {
  double t0 = 0.0, t1 = 1.0;
  const Vector2d d = b - a;
  const double lo[2] = {-hx, -hy}, hi[2] = {hx, hy};
  for (int k = 0; k < 2; ++k) {
    if (std::abs(d[k]) < 1e-15) {
      if (a[k] < lo[k] || a[k] > hi[k]) return false;
      continue;
    }
    double u = (lo[k] - a[k]) / d[k], v = (hi[k] - a[k]) / d[k];
    if (u > v) std::swap(u, v);
    t0 = std::max(t0, u);
    t1 = std::min(t1, v);
    if (t0 > t1) return false;
  }
  return true;
}

double point_segment_distance(const Vector2d& p, const Vector2d& a, const Vector2d& b) {
  const Vector2d d = b - a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

}  // namespace

SafetySystem::SafetySystem(const Scene& scene, double dt)
    : scene_(scene), safety_(scene.safety), dt_(dt),
      monitoring_(safety_.mode == SafetyMode::on || (safety_.mode == SafetyMode::automatic && !scene.faults.empty())),
      active_(monitoring_ || !scene.faults.empty()),
      started_(scene.faults.size(), 0), ended_(scene.faults.size(), 0),
      rng_(mix(scene.seed ^ 0x5afe5afe5afe5afeULL)) {}

bool SafetySystem::in_interval(const FaultSpec& f, double time) const {
  return time >= f.start - 1e-12 && time < f.start + f.duration - 1e-12;
}

void SafetySystem::note(double time, const std::string& what, const std::string& fault, int robot,
                        const std::string& detail) {
  log_.push_back(SafetyRecord{time, what, fault, robot, detail});
}

void SafetySystem::begin_step(double time, const Pose2& object, Box2dWorld& world, ClearanceMonitor& monitor) {
  for (std::size_t i = 0; i < scene_.faults.size(); ++i) {
    const FaultSpec& f = scene_.faults[i];
    const std::string name = fault_name(f.kind);
    const std::string who = f.robot < 0 ? "both robots" : "robot " + std::to_string(f.robot + 1);
    if (!started_[i] && time >= f.start - 1e-12) {
      started_[i] = 1;
      std::string detail = name + " (" + who + ")";
      if (f.kind == FaultKind::localization_jump) {
        for (int r = 0; r < 2; ++r)
          if (applies(f, r)) jump_[static_cast<std::size_t>(r)] += f.offset;
        detail += ": believed pose moved by (" + text(f.offset.x()) + ", " + text(f.offset.y()) + ", " +
                  text(f.offset.z()) + ")";
      } else if (f.kind == FaultKind::obstacle_appears) {
        const Vector2d u(std::cos(object.z()), std::sin(object.z()));
        const Circle c{object.head<2>() + (scene_.object.length / 2 + f.distance + f.radius) * u, f.radius};
        world.add_circle(c);
        monitor.add_circle(c);
        detail = name + ": circle r = " + text(f.radius) + " m at (" + text(c.center.x()) + ", " +
                 text(c.center.y()) + "), " + text(f.distance) + " m ahead of the object";
      } else if (f.kind == FaultKind::laser_dropout || f.kind == FaultKind::wheel_slowdown) {
        detail += ", fraction " + text(f.fraction);
      }
      if (interval_fault(f.kind) && std::isfinite(f.duration)) detail += ", for " + text(f.duration) + " s";
      note(time, "fault_start", name, f.robot, detail);
    }
    if (started_[i] && !ended_[i] && interval_fault(f.kind) && time >= f.start + f.duration - 1e-12) {
      ended_[i] = 1;
      note(time, "fault_end", name, f.robot, name + " (" + who + ") over");
    }
  }
}

bool SafetySystem::filter_scan(LaserScan& scan) const {
  bool delivered = true;
  for (const FaultSpec& f : scene_.faults) {
    if (!applies(f, scan.robot) || !in_interval(f, scan.time)) continue;
    if (f.kind == FaultKind::laser_blackout) {
      scan.ranges.setConstant(kInf);
      delivered = false;
    } else if (f.kind == FaultKind::laser_dropout) {
      const std::uint64_t base = mix(scene_.seed ^ mix(static_cast<std::uint64_t>(scan.robot) + 1) ^
                                     mix(static_cast<std::uint64_t>(std::llround(scan.time * 1e6))));
      for (Eigen::Index k = 0; k < scan.ranges.size(); ++k) {
        const double u = static_cast<double>(mix(base + static_cast<std::uint64_t>(k)) >> 11) * 0x1.0p-53;
        if (u < f.fraction) scan.ranges[k] = kInf;
      }
    }
  }
  return delivered;
}

void SafetySystem::apply_wheels(double time, std::array<Vector2d, 2>* velocity) const {
  for (const FaultSpec& f : scene_.faults) {
    if ((f.kind != FaultKind::wheel_stall && f.kind != FaultKind::wheel_slowdown) || !in_interval(f, time)) continue;
    const double factor = f.kind == FaultKind::wheel_stall ? 0.0 : f.fraction;
    for (int r = 0; r < 2; ++r)
      if (applies(f, r)) (*velocity)[static_cast<std::size_t>(r)] *= factor;
  }
}

double SafetySystem::intrusion(const std::vector<Vector2d>& points, const Pose2& object,
                               const std::array<Pose2, 2>& robots, const Vector2d& direction, double reach) const {
  const double c = std::cos(object.z()), s = std::sin(object.z());
  const auto local = [&](const Vector2d& p) {
    const Vector2d d = p - object.head<2>();
    return Vector2d(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  };
  const Vector2d u_local(c * direction.x() + s * direction.y(), -s * direction.x() + c * direction.y());
  const double hx = scene_.object.length / 2 + 0.01, hy = scene_.object.width / 2 + 0.01;
  const double rr = scene_.robot.radius + 0.01;
  double best = kInf;
  for (const Vector2d& p : points) {
    // The return is in the path of the footprint swept `reach` ahead: p − t·u inside it for some t.
    const Vector2d pl = local(p);
    bool hit = segment_hits_box(pl, pl - reach * u_local, hx, hy);
    for (const Pose2& r : robots)
      hit = hit || point_segment_distance(r.head<2>(), p, p - reach * direction) <= rr;
    if (hit) best = std::min(best, (p - object.head<2>()).dot(direction));
  }
  return best;
}

}  // namespace detail

}  // namespace hyperspring
