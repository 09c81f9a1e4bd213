// The feasibility oracle (feasibility.hpp): plan on the truth, then prove it.
#include "hyperspring/sim/feasibility.hpp"

#include <algorithm>
#include <cmath>
#include <limits>


namespace hyperspring {

Se2PlannerSettings se2_settings_for(const Scene& scene, const Se2PlannerSettings& base) {
  Se2PlannerSettings s = base;
  s.lower = scene.workspace.lower;
  s.upper = scene.workspace.upper;
  s.points = scene.path_points;
  return s;
}

Se2System se2_system_for(const Scene& scene) {
  Se2System sys;
  sys.length = scene.object.length;
  sys.width = scene.object.width;
  sys.s1 = scene.object.s1;
  sys.s2 = scene.object.s2;
  sys.robot_radius = scene.robot.radius;
  return sys;
}

Se2PlannerSettings feasibility_settings() {
  Se2PlannerSettings s;
  s.margin = 0.01;
  s.iterations = 50000;
  return s;
}

FeasibilityResult feasibility_witness(const Scene& scene, const Se2PlannerSettings& settings) {
  scene.validate();
  const Obstacles truth = scene.true_obstacles();
  const Se2System sys = se2_system_for(scene);
  const Se2PlannerSettings s = se2_settings_for(scene, settings);
  FeasibilityResult out;
  if (se2_system_clearance(truth, sys, scene.start) < s.margin) {
    out.status = "start blocked";
    return out;
  }
  if (se2_system_clearance(truth, sys, scene.goal) < s.margin) {
    out.status = "goal blocked";
    return out;
  }
  out.plan = plan_se2(truth, sys, scene.start, scene.goal, s);
  if (!out.plan.solved) {
    out.status = "none found within budget";
    return out;
  }
  const CertificateSettings cs;
  out.certificate = certify_path(out.plan.object_poses, sys.length, sys.width, truth, cs);
  out.system_clearance = se2_path_clearance(truth, sys, out.plan.object_poses, cs.corner_tolerance);
  out.found = out.certificate.collision_free && out.certificate.clearance_lower_bound > 0.0 &&
              out.system_clearance - cs.corner_tolerance / 2.0 > 0.0;
  out.status = out.found ? "certified" : "not certified";
  if (out.found) out.object_poses = out.plan.object_poses;
  return out;
}

}  // namespace hyperspring
