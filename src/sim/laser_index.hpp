// Private, part of the Box2D adapter (with box2d_world.cpp, the only files that include Box2D):
// the laser world's static fixtures in a segment grid built once, so that a beam tests the
// fixtures near it instead of walking Box2D's tree. The answer is Box2D's own, bit for bit: each
// candidate is tested with the fixture's float ray cast exactly as b2World::RayCast would, and
// only when the outcome cannot depend on the order of Box2D's tree walk (one closest fixture in
// Box2D's float fractions, and it also gives the smallest exact distance) is the answer taken;
// otherwise the caller casts through Box2D's tree (laser_index.cpp explains why that suffices).
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "hyperspring/types.hpp"
#include "sim/segment_grid.hpp"

class b2Fixture;
struct b2Vec2;

namespace hyperspring::detail {

class LaserIndex {
 public:
  /// Static fixtures from which the index is worth its walk over Box2D's tree.
  static constexpr std::size_t kWorthFrom = 64;

  /// Distance [m] of a fixture that Box2D's float test hit at `fraction` (what b2World::RayCast's
  /// callback computes: the exact double hit, or Box2D's float answer for a grazing beam).
  using HitDistance = std::function<double(b2Fixture*, float fraction)>;

  /// Indexes the static fixtures (their float AABB, inflated by a margin far above float
  /// rounding); `movers` are tested on every cast.
  void build(const std::vector<b2Fixture*>& statics, const std::vector<b2Fixture*>& movers);
  bool built() const { return built_; }
  void invalidate() { built_ = false; }

  /// The cast of a → b (Box2D's frame; `range` [m] = |b − a| in metres): true with *distance set
  /// (+inf for no hit; the caller applies max_range) when the answer is Box2D's for certain,
  /// false when only Box2D's tree walk can say.
  bool cast(const b2Vec2& a, const b2Vec2& b, double range, const HitDistance& distance, double* out) const;

  /// Casts answered by the index and casts left to Box2D's tree, since build.
  std::size_t answered() const { return answered_; }
  std::size_t deferred() const { return deferred_; }

 private:
  bool defer() const;
  struct Hit {
    b2Fixture* fixture;
    float fraction;
  };
  SegmentGrid grid_;
  mutable std::vector<Hit> hits_;             // the cast's hits with the full clip
  mutable std::vector<b2Fixture*> misses_;    // and the polygons it tested and missed
  std::vector<b2Fixture*> statics_, movers_;
  bool built_ = false;
  mutable std::size_t answered_ = 0, deferred_ = 0;
};

}  // namespace hyperspring::detail
