// Private: the SE(2) planner's path post-processing: a deterministic greedy shortcut over
// the simplified vertices and the resampling to the scene's point count that keeps every
// vertex (so each output chord is part of a checked motion).
#pragma once

#include "hyperspring/planning/se2_planner.hpp"
#include "planning/se2_clearance.hpp"

namespace hyperspring::detail {

/// From each kept vertex, jumps to the farthest later vertex reachable by one valid motion.
PoseMatrix greedy_shortcut(const PoseMatrix& vertices, const Se2Clearance& field, const Se2PlannerSettings& settings);

/// Fills result.object_poses (settings.points poses containing every vertex of
/// result.raw_path when there are at most that many), P, Q, length and min_clearance.
void fill_output(Se2PlanResult& result, const Se2Clearance& field, const Se2System& system,
                 const Se2PlannerSettings& settings);

}  // namespace hyperspring::detail
