// Obstacle points as the robots' lasers would sense them along a path: a scan of each robot at
// each pose, cast by the simulator's own lasers (exact obstacle geometry, occlusion, range
// limit, the scene's noise and dropouts), placed with the true poses. The optimiser's input in
// optimize mode with sensed points (docs/evaluation.md, "Realistic sensing").
#pragma once

#include <cstdint>

#include "hyperspring/sim/scene.hpp"
#include "hyperspring/types.hpp"

namespace hyperspring {

/// The returns of scans of both robots (robot 1 first) at each of the object poses (N×3, ≥ 1 row),
/// with the scene's laser, true obstacles and walls; the noise and dropouts are drawn from `seed`
/// (the lasers' streams of that seed, pose after pose). Thinned to the first return per
/// `spacing` × `spacing` cell (0: every return). M×2 [m]; throws std::invalid_argument on bad input.
RowMatrixX2d sensed_points_along(const Scene& scene, const PoseMatrix& object_poses, std::uint64_t seed,
                                 double spacing);

}  // namespace hyperspring
