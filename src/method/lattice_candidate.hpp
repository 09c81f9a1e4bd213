// Lattice candidates of the `adaptive` correction (docs/method.md, "Lattice candidates"):
// every interior pose of a path may move by a lateral offset o ∈ {−O, …, O} (step Δo)
// along its own left normal and turn by δ ∈ {−T, …, T} (step Δδ); a dynamic programme
// over the stations picks the sequence that minimises
//   Σ_i [ c_clear(d_i) + (w_o o_i² + w_δ δ_i²) s ] + Σ_i [ w_s ((o_{i+1} − o_i)/s)² + w_t ((δ_{i+1} − δ_i)/s)² ] s,
// s the mean station spacing, d_i the exact clearance of the object rectangle and both
// robot discs at the moved pose against the sensed points, c_clear a steep penalty below
// the certification margin and a quadratic one up to a target clearance. The ends stay
// where they are (the springs pin them too). Deterministic: ties go to the lowest index.
// Private to the adaptive correction.
#pragma once

#include "hyperspring/method/adaptive_settings.hpp"
#include "hyperspring/types.hpp"

namespace hyperspring::detail {

struct LatticeGeometry {
  double length = 0.0, width = 0.0;  ///< object L × H [m]
  double s1 = 0.0, s2 = 0.0;         ///< robot disc centres on the long axis, local x [m]
  double robot_radius = 0.0;         ///< [m]
  double margin = 0.0;               ///< certification margin [m]
};

/// The lattice candidate for `base` (object centre poses, N×3): same N, first and last
/// pose unchanged. Points: the sensed obstacle points (M×2). Settings: the lattice_* fields.
PoseMatrix lattice_candidate(const PosesRef& base, const PointsRef& points, const LatticeGeometry& g,
                             const AdaptiveSettings& a);

}  // namespace hyperspring::detail
