// Private: formation control that cannot tear the object.
// In relative mode the robots do not act on two independent global estimates. The
// object heading is measured at the supports (each support's turntable reads the
// object's heading relative to its robot, with small noise; the robot adds its own
// believed heading; the two readings are averaged). Each robot's localised position
// implies an object centre (position − s_i·u(heading)); the two are fused weighted by
// the inverse of each localiser's position variance (so a robot whose registration
// failed leans on the other), and both supports are placed on the fused centre at
// s1, s2 along the measured heading. The two believed support positions are then
// exactly C apart, like the setpoints, so the robots never command a stretch of the
// object from two disagreeing estimates. On top of that,
// each command gets compliance × the support force measured along the object axis
// (robot mass × the velocity change the joint imposed during the last period), so a
// robot yields to a pull before the drop threshold. docs/simulator.md, "Formation".
#pragma once

#include <array>
#include <random>

#include "hyperspring/sim/scene.hpp"
#include "hyperspring/types.hpp"
#include "sim/robot_model.hpp"

namespace hyperspring::detail {

class FormationController {
 public:
  /// Resolves `automatic` (relative iff localisation drifts); the relative-heading stream of `scene.seed`.
  explicit FormationController(const Scene& scene);
  bool relative() const { return relative_; }

  /// Believed poses the robots act on, from their localised poses. Independent: unchanged.
  /// Relative: both supports on the variance-weighted object centre, along the measured heading
  /// (`object_heading` is the true one the supports read, `truth` the robots' true poses,
  /// `variance` each localiser's position variance [m²]). Headings stay the localised ones.
  std::array<Pose2, 2> believed(const std::array<Pose2, 2>& localized, const std::array<Pose2, 2>& truth,
                                double object_heading, const std::array<double, 2>& variance);

  /// Adds the compliance term to both commands (relative mode only): `force[i]` is the mean
  /// force on robot i over the last period [N], projected on the object axis between the believed supports.
  void comply(SupportCommand& command, const std::array<Vector2d, 2>& force, const std::array<Pose2, 2>& believed) const;

 private:
  bool relative_ = false;
  double s1_, s2_, noise_, compliance_;
  std::mt19937_64 rng_;
};

}  // namespace hyperspring::detail
