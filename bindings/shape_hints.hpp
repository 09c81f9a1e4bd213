// Typed handles (common.hpp) of the obstacle shapes a binding converts itself: a bound class
// or its array form, so the stub says e.g. `ConvexPolygon | numpy.typing.ArrayLike`.
#pragma once

#include "common.hpp"
#include "hyperspring/geometry/obstacles.hpp"

namespace hyperspring::bindings {

struct PolygonLikeHint {
  static constexpr auto name = py::detail::make_caster<ConvexPolygon>::name + py::detail::const_name(" | numpy.typing.ArrayLike");
};
struct CircleLikeHint {
  static constexpr auto name = py::detail::make_caster<Circle>::name + py::detail::const_name(" | numpy.typing.ArrayLike");
};
struct PolygonsHint {
  static constexpr auto name = py::detail::const_name("collections.abc.Sequence[") + PolygonLikeHint::name + py::detail::const_name("] | None");
};
struct CirclesHint {
  static constexpr auto name = py::detail::const_name("collections.abc.Sequence[") + CircleLikeHint::name + py::detail::const_name("] | None");
};
using PolygonLike = Hinted<PolygonLikeHint>;  // ConvexPolygon or (K, 2) vertices
using CircleLike = Hinted<CircleLikeHint>;    // Circle or (x, y, radius)
using OptionalPolygons = Hinted<PolygonsHint>;
using OptionalCircles = Hinted<CirclesHint>;

}  // namespace hyperspring::bindings
