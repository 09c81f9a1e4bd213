// The laser's static-fixture index. Why its answers are Box2D's: b2World::RayCast walks its tree
// and reports each fixture whose float ray cast hits within the current clip, then clips to that
// fixture's fraction; the adapter's answer is the smallest distance over the reported fixtures.
// A fixture that no candidate test hits with the full clip is never reported (the first report
// meets the full clip), so "no hit" is certain. When exactly one fixture X has the smallest float
// fraction and also the smallest distance, X is reported whatever the walk's order (every fixture
// reported before it has a larger fraction, so X meets a clip at or above its own; X is checked to
// hit with the tightest such clip, the next float above its fraction, too) and nothing after it is (the clip is then X's fraction),
// so the answer is X's distance. Any other case (ties, or a farther fraction with a shorter exact
// distance) depends on the walk's order and is left to the tree, and so is a beam that passes a
// polygon's vertex at float-rounding distance (see grazes). Fixtures beyond the walk's stop
// lie past every hit found by more than kStopMargin and cannot change either test.
#include "sim/laser_index.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace hyperspring::detail {

namespace {
constexpr double kBoxMargin = 0.05;   // [m] around each fixture's float AABB in the grid
constexpr double kStopMargin = 0.02;  // [m] past the nearest hit before the walk stops
constexpr double kGrazeTolerance = 1e-5;  // [m per m of coordinate] far above float rounding
// Does the segment a→b pass a vertex of a polygon fixture, up to the fraction `upto`, closer than
// float rounding could matter? There Box2D's float test can hit with a tighter clip and miss with
// the full one (its exit and entry fractions a rounding apart), which only the tree walk's order
// decides.
struct Graze {
  Vector2d a0, u;
  double len, upto_m, tol;
  Graze(const b2Vec2& a, const b2Vec2& b, double upto) : a0(a.x, a.y) {
    const Vector2d d(static_cast<double>(b.x) - a.x, static_cast<double>(b.y) - a.y);
    len = d.norm();
    u = d / len;
    upto_m = upto * len;
    tol = kGrazeTolerance * (1.0 + std::max({std::abs(a0.x()), std::abs(a0.y()), std::abs(a0.x() + d.x()),
                                             std::abs(a0.y() + d.y())}));
  }
  bool grazes(const b2Fixture* f) const {
    if (f->GetType() != b2Shape::e_polygon) return false;
    const b2PolygonShape* p = static_cast<const b2PolygonShape*>(f->GetShape());
    const b2Transform& xf = f->GetBody()->GetTransform();
    for (int32 i = 0; i < p->m_count; ++i) {
      const b2Vec2 v = b2Mul(xf, p->m_vertices[i]);
      const Vector2d r = Vector2d(v.x, v.y) - a0;
      const double along = r.dot(u);
      if (along < -tol || along > upto_m + tol) continue;
      if (std::abs(r.x() * u.y() - r.y() * u.x()) <= tol) return true;
    }
    return false;
  }
};

}  // namespace

void LaserIndex::build(const std::vector<b2Fixture*>& statics, const std::vector<b2Fixture*>& movers) {
  statics_ = statics;
  movers_ = movers;
  std::vector<SegmentGrid::Box> boxes;
  boxes.reserve(statics_.size());
  Vector2d lo = Vector2d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const b2Fixture* f : statics_) {
    b2AABB aabb;
    f->GetShape()->ComputeAABB(&aabb, f->GetBody()->GetTransform(), 0);
    SegmentGrid::Box b;
    b.lo = Vector2d(aabb.lowerBound.x, aabb.lowerBound.y) - Vector2d::Constant(kBoxMargin);
    b.hi = Vector2d(aabb.upperBound.x, aabb.upperBound.y) + Vector2d::Constant(kBoxMargin);
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
    boxes.push_back(b);
  }
  double cell = 1.0;
  if (!boxes.empty()) {
    const double area = std::max((hi - lo).prod(), 1e-6);
    cell = std::clamp(std::sqrt(area / static_cast<double>(boxes.size())), 0.25, 4.0);
  }
  grid_.build(boxes, cell);
  built_ = true;
  answered_ = deferred_ = 0;
}

bool LaserIndex::cast(const b2Vec2& a, const b2Vec2& b, double range, const HitDistance& distance, double* out) const {
  b2RayCastInput in;
  in.p1 = a;
  in.p2 = b;
  in.maxFraction = 1.0f;
  hits_.clear();
  misses_.clear();
  float f_min = std::numeric_limits<float>::infinity();
  const auto test = [&](b2Fixture* f) {
    b2RayCastOutput o;
    if (!f->RayCast(&o, in, 0)) {
      if (f->GetType() == b2Shape::e_polygon) misses_.push_back(f);  // a circle's test is monotone in the clip
      return;
    }
    hits_.push_back({f, o.fraction});
    f_min = std::min(f_min, o.fraction);
  };
  for (b2Fixture* f : movers_) test(f);
  const double margin = kStopMargin / range;
  grid_.walk(Vector2d(a.x, a.y), Vector2d(b.x, b.y), [&](double s) { return !(s > static_cast<double>(f_min) + margin); },
             [&](std::size_t i) { test(statics_[i]); });
  if (hits_.empty()) {  // the first report meets the full clip: Box2D reports nothing either
    ++answered_;
    *out = std::numeric_limits<double>::infinity();
    return true;
  }
  // X: the one hit at the smallest fraction, which must also be the nearest exactly. A hit whose
  // fraction lies farther than the margin beyond X's distance cannot be nearer exactly.
  b2Fixture* x = nullptr;
  for (const Hit& h : hits_)
    if (h.fraction == f_min) {
      if (x != nullptr) return defer();
      x = h.fixture;
    }
  const double t_x = distance(x, f_min);
  for (const Hit& h : hits_)
    if (h.fixture != x && static_cast<double>(h.fraction) * range <= t_x + kStopMargin && distance(h.fixture, h.fraction) < t_x)
      return defer();
  b2RayCastInput tight = in;
  tight.maxFraction = std::nextafter(f_min, 2.0f);  // the tightest clip X can meet before its report
  b2RayCastOutput o;
  if (!(x->RayCast(&o, tight, 0) && o.fraction == f_min)) return defer();
  const Graze g(a, b, (t_x + kStopMargin) / range);
  if (g.grazes(x)) return defer();
  for (const b2Fixture* f : misses_)
    if (g.grazes(f)) return defer();
  ++answered_;
  *out = t_x;
  return true;
}

bool LaserIndex::defer() const {
  ++deferred_;
  return false;
}

}  // namespace hyperspring::detail
