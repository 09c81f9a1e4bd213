// In the closed loop: the localisation seam (open-loop drift, map correction) and
// formation control from relative geometry, with compliance.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "hyperspring/sim/simulator.hpp"
#include "sim_test_scenes.hpp"

namespace hs = hyperspring;
using hs::testing::doorway_scene;

namespace {

/// The doorway (map right), drift 0.03 m/√m and 0.015 rad/√m, 2 cm laser noise.
hs::Scene drifting(std::uint64_t seed) {
  hs::Scene s = doorway_scene(0.0, 0.0, 1.2);
  s.localization.drift_xy = 0.03;
  s.localization.drift_theta = 0.015;
  s.laser.noise_std = 0.02;
  s.laser.beams = 360;
  s.laser.angle_increment = hs::kTwoPi / 360.0;
  s.seed = seed;
  return s;
}

}  // namespace

TEST(Localization17, DriftZeroRunsOpenLoopAndIndependentByDefault) {
  const hs::SimulationResult r = hs::Simulator(doorway_scene(0.0, 0.0)).run();
  EXPECT_EQ(r.localization_model, "open_loop_drift");
  EXPECT_FALSE(r.relative_formation);
  EXPECT_EQ(r.localization_corrections, 0);
  EXPECT_EQ(r.max_localization_error, 0.0);
  // The believed object pose comes from the supports (Eq. 8): at drift 0 it differs from the
  // physics body only by the joints' slack.
  EXPECT_LT(r.final_localization_error, 1e-4);
  EXPECT_EQ(r.localization_error.rows(), r.t.size());
  EXPECT_EQ(r.localization_rejections.sum(), 0.0);
  EXPECT_NEAR(r.final_believed_position_error, r.goal_position_error, 1e-4);
}

TEST(Localization17, MapCorrectionBoundsTheErrorThatOpenLoopLetsGrow) {
  double open_final = 0.0, corrected_final = 0.0;
  for (std::uint64_t seed = 0; seed < 4; ++seed) {
    hs::Scene s = drifting(seed);
    const hs::SimulationResult on = hs::Simulator(s).run();
    EXPECT_EQ(on.localization_model, "map_correction");
    EXPECT_TRUE(on.relative_formation);
    EXPECT_GT(on.localization_corrections, 0);
    EXPECT_FALSE(on.dropped);
    corrected_final += on.final_localization_error;
    s.localization.model = "open_loop_drift";
    s.controller.formation = hs::FormationControl::independent;
    open_final += hs::Simulator(s).run().final_localization_error;
  }
  EXPECT_LT(corrected_final, 0.3 * open_final);
  EXPECT_LT(corrected_final / 4.0, 0.02);
}

TEST(Localization17, RelativeFormationKeepsTheBelievedSupportsExactlyCApart) {
  const hs::Scene s = drifting(3);
  const hs::SimulationResult r = hs::Simulator(s).run();
  const double C = s.object.s2 - s.object.s1;
  for (Eigen::Index k = 0; k < r.t.size(); ++k)
    ASSERT_NEAR((r.robot2_believed.row(k).head<2>() - r.robot1_believed.row(k).head<2>()).norm(), C, 1e-9) << k;
  EXPECT_LT(r.max_joint_force, 0.5 * s.simulation.max_joint_force);
}

TEST(Localization17, RegistrationsThatFailAreCountedAndFlagged) {
  hs::Scene s = drifting(1);
  s.prior_map = hs::ObstacleSet{};  // the map knows nothing: every registration lacks matches
  s.workspace.walls = false;
  const hs::SimulationResult r = hs::Simulator(s).run();
  EXPECT_EQ(r.localization_corrections, 0);
  EXPECT_GT(r.localization_rejected_few_points, 0);
  EXPECT_EQ(static_cast<long>(r.localization_rejections.sum()), r.localization_rejected_few_points +
                                                                     r.localization_rejected_map_mismatch +
                                                                     r.localization_rejected_degenerate);
}

TEST(Localization17, ComplianceYieldsToTheOffsetHook) {
  // The test hook commands the robots apart by 5 cm: relative formation with compliance
  // yields less force than without.
  hs::Scene s = drifting(0);
  s.controller.formation = hs::FormationControl::relative;
  const auto peak = [&](double compliance) {
    s.controller.compliance = compliance;
    hs::Simulator sim(s);
    sim.set_formation_offset(0.05);
    for (int k = 0; k < 40 && sim.step();) ++k;
    return sim.result().max_joint_force;
  };
  EXPECT_LT(peak(1e-4), peak(0.0));
}

TEST(Localization17, BadSettingsNameTheField) {
  const auto message = [](const hs::Scene& s) {
    try {
      hs::Simulator sim(s);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  // Deliberately a table: one bad field and the key path its message names, per case.
  hs::Scene s = drifting(0);
  s.localization.correction_rate = 0.0;
  EXPECT_NE(message(s).find("localization.correction_rate"), std::string::npos);
  s = drifting(0);
  s.localization.correction_rate = 100.0;
  EXPECT_NE(message(s).find("localization.correction_rate"), std::string::npos);
  s = drifting(0);
  s.localization.correction_beam_stride = 0;
  EXPECT_NE(message(s).find("localization.correction_beam_stride"), std::string::npos);
  s = drifting(0);
  s.localization.correction_min_points = 2;
  EXPECT_NE(message(s).find("localization.correction_min_points"), std::string::npos);
  s = drifting(0);
  s.localization.correction_max_distance = -1.0;
  EXPECT_NE(message(s).find("localization.correction_max_distance"), std::string::npos);
  s = drifting(0);
  s.localization.correction_min_inlier_fraction = 1.5;
  EXPECT_NE(message(s).find("localization.correction_min_inlier_fraction"), std::string::npos);
  s = drifting(0);
  s.controller.relative_heading_noise = -0.1;
  EXPECT_NE(message(s).find("controller.relative_heading_noise"), std::string::npos);
  s = drifting(0);
  s.controller.compliance = std::nan("");
  EXPECT_NE(message(s).find("controller.compliance"), std::string::npos);
}
