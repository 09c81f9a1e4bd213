// The feasibility oracle: the SE(2) planner run on a scene's TRUE obstacles,
// returning a path the collision certificate proves collision-free (the rectangle, motion
// included) with both robot discs clear too, or "none found within budget". Used by the
// evaluation harness to label scenes whose generator could not build a witness. A "none"
// is not a proof of infeasibility: sampling-based planners are only probabilistically complete.
#pragma once

#include <string>

#include "hyperspring/geometry/collision_certificate.hpp"
#include "hyperspring/planning/se2_planner.hpp"
#include "hyperspring/sim/scene.hpp"

namespace hyperspring {

struct FeasibilityResult {
  bool found = false;  ///< a certified path exists (status "certified")
  /// "certified", "none found within budget", "start blocked", "goal blocked" (clearance
  /// below the margin on the truth), or "not certified" (a plan the certificate rejected).
  std::string status;
  PoseMatrix object_poses = PoseMatrix(0, 3);  ///< the witness (scene.path_points poses), empty unless found
  CertificateResult certificate;  ///< certify_path of the witness on the truth (the rectangle, motion included)
  /// Smallest exact clearance of the rectangle and both discs over the witness's motions,
  /// sampled so that no point moves more than certificate tolerance (2 mm) between samples [m];
  /// the continuous motion keeps at least this − 1 mm.
  double system_clearance = 0.0;
  Se2PlanResult plan;  ///< the planner's own result
};

/// Planner settings for a scene: bounds = the workspace, points = scene.path_points; the rest
/// from `base`.
Se2PlannerSettings se2_settings_for(const Scene& scene, const Se2PlannerSettings& base = {});
/// The carried system of a scene (object L, H, supports and the robots' radius).
Se2System se2_system_for(const Scene& scene);

/// The oracle's defaults: RRT-Connect, margin 1 cm, 50 000 iterations, seed 0.
Se2PlannerSettings feasibility_settings();

/// Plans on scene.true_obstacles() from scene.start to scene.goal and certifies the result.
/// scene.validate() first (std::invalid_argument naming the field).
FeasibilityResult feasibility_witness(const Scene& scene, const Se2PlannerSettings& settings = feasibility_settings());

}  // namespace hyperspring
