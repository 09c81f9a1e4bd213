// The obstacle models as plug-ins (src/method/models/, model_registry.cpp): the
// registry, each model's own diagnostics and validation, and the driver's parts
// (candidate lists, hit buffer) on their own.
#include <gtest/gtest.h>

#include <cmath>

#include "hyperspring/method/spring_path_optimizer.hpp"
#include "method/candidate_lists.hpp"
#include "method/model_registry.hpp"
#include "method/models/none.hpp"
#include "test_utils.hpp"

using namespace hyperspring;

namespace {
// L = 2, H = 0.5, C = 1.5; a two-point path is not updated, so its diagnostics
// are those of the given poses.
const HyperellipticPotential kObject(2.0, 0.5, 1.5);
RowMatrixX2d two_points() {
  RowMatrixX2d P(2, 2);
  P << 0.0, 0.0, 5.0, 0.0;
  return P;
}
// The two-point path optimised with `model` against one point 0.3 m from robot 1's P_0 = (0, 0).
OptimizerResult near_one_point(ObstacleModel model) {
  RowMatrixX2d obs(1, 2);
  obs << 0.0, 0.3;
  OptimizerSettings s;
  s.model = model;
  return SpringPathOptimizer(kObject, s).optimize(two_points(), VectorXd::Zero(2), obs);
}
}  // namespace

TEST(ObstacleModelRegistry, ListsTheModelsByNameAndMapsTheEnum) {
  // The built-ins first, in registration order (plug-ins such as the test tree's toy follow).
  const std::vector<std::string> names = obstacle_model_names();
  ASSERT_GE(names.size(), 4u);
  EXPECT_EQ(std::vector<std::string>(names.begin(), names.begin() + 4),
            (std::vector<std::string>{"hyperelliptic", "compression_spring", "none", "adaptive"}));
  for (ObstacleModel m : {ObstacleModel::hyperelliptic, ObstacleModel::compression_spring, ObstacleModel::none})
    EXPECT_EQ(obstacle_model_from_name(obstacle_model_name(m)), m);
  EXPECT_INVALID(obstacle_model_from_name("potential"), "model must be one of hyperelliptic, compression_spring, none, adaptive");
  EXPECT_INVALID(detail::find_model(static_cast<ObstacleModel>(42)), "got enum value 42");
}

TEST(ObstacleModelRegistry, EachModelValidatesItsOwnSettings) {
  OptimizerSettings s;
  s.baseline_radius = 0.0;
  EXPECT_INVALID(detail::find_model("compression_spring").validate(s, KeyPaths{}), "baseline_radius");
  EXPECT_NO_THROW(detail::find_model("hyperelliptic").validate(s, KeyPaths{}));
  EXPECT_INVALID(SpringPathOptimizer(kObject, s), "baseline_radius");  // validate() checks every model's fields
  s.baseline_radius = 0.6;
  s.baseline_k = -1.0;
  EXPECT_INVALID(validate(s), "baseline_k");
}

namespace {
// A plug-in as a user would write one: no enum value, its own coefficient names.
struct ExamplePlugin {
  static constexpr const char* kName = "example_plugin";
  static constexpr const char* kParameters[] = {"gain", "radius"};
  static void validate(const OptimizerSettings&, const KeyPaths&) {}
};
OptimizerResult run_example(const detail::OptimizeCall&) { return {}; }
}  // namespace

TEST(ObstacleModelRegistry, APluginNeedsNoEnumValueAndListsItsParameters) {
  const detail::ModelEntry e = detail::model_entry<ExamplePlugin>(&run_example);
  EXPECT_STREQ(e.name, "example_plugin");
  EXPECT_FALSE(e.id.has_value());
  EXPECT_EQ(e.parameters, (std::vector<std::string>{"gain", "radius"}));
  const detail::ModelEntry builtin = detail::find_model("hyperelliptic");
  EXPECT_EQ(builtin.id, ObstacleModel::hyperelliptic);
  EXPECT_TRUE(builtin.parameters.empty());
}

TEST(ObstacleModelRegistry, TheModelIsSelectedByNameOrByItsEnumValue) {
  RowMatrixX2d obs(1, 2);
  obs << 0.0, 0.3;
  OptimizerSettings s;  // model = hyperelliptic
  s.model = "none";
  EXPECT_EQ(selected_model_name(s), "none");
  const OptimizerResult r = SpringPathOptimizer(kObject, s).optimize(two_points(), VectorXd::Zero(2), obs);
  EXPECT_EQ(r.active_points, 0);  // none's diagnostics, not the potential's
  s.model = "potential";
  EXPECT_INVALID(validate(s), "model must be one of hyperelliptic, compression_spring, none, adaptive");
  EXPECT_INVALID(validate(s), "got 'potential'");
  s.model = ObstacleModel::hyperelliptic;
  EXPECT_EQ(selected_model_name(s), "hyperelliptic");
  for (ObstacleModel m : {ObstacleModel::hyperelliptic, ObstacleModel::compression_spring, ObstacleModel::none,
                          ObstacleModel::adaptive})
    EXPECT_EQ(ModelChoice(m).name(), obstacle_model_name(m));  // the header's names are the registry's
}

TEST(ObstacleModelRegistry, ModelParametersMustBeTheSelectedModels) {
  OptimizerSettings s;
  s.model_parameters["gain"] = 1.0;
  EXPECT_INVALID(validate(s), "model_parameters: 'gain' is not a parameter of model hyperelliptic (it takes none)");
  s.model_parameters.clear();
  EXPECT_NO_THROW(validate(s));
}

TEST(ObstacleModels, NoneReportsNoPushNoActivePointNoDistance) {
  const OptimizerResult r = near_one_point(ObstacleModel::none);
  EXPECT_EQ(r.active_points, 0);
  EXPECT_EQ(r.repulsion.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_TRUE(std::isinf(r.min_distance[0]) && std::isinf(r.min_distance[1]));
}

TEST(ObstacleModels, CompressionSpringDiagnosticsAreItsSprings) {
  // One point 0.3 m from robot 1's P_0 = (0, 0), beyond r0 = 0.6 of Q_0 = (1.5, 0).
  const OptimizerResult r = near_one_point(ObstacleModel::compression_spring);
  OptimizerSettings s;  // the defaults near_one_point ran with
  s.model = ObstacleModel::compression_spring;
  EXPECT_EQ(r.active_points, 1);
  EXPECT_DOUBLE_EQ(r.min_distance[0], 0.3);
  EXPECT_TRUE(std::isinf(r.min_distance[1]));
  EXPECT_NEAR(r.repulsion(0, 0), 0.0, 1e-15);
  EXPECT_NEAR(r.repulsion(0, 1), -s.baseline_k * (s.baseline_radius - 0.3), 1e-15);  // away from the point
  EXPECT_EQ(r.repulsion.row(1).cwiseAbs().maxCoeff(), 0.0);
  // A point within r0 of both robots is two springs (0.78 m from each, r0 = 0.8).
  RowMatrixX2d obs(1, 2);
  obs << 0.75, 0.2;
  s.baseline_radius = 0.8;
  EXPECT_EQ(SpringPathOptimizer(kObject, s).optimize(two_points(), VectorXd::Zero(2), obs).active_points, 2);
}

TEST(ObstacleModels, HyperellipticDiagnosticsAreThePotentials) {
  RowMatrixX2d obs(3, 2);
  obs << 0.2, 0.5, 1.0, -0.6, 5.0, 0.45;
  const OptimizerResult r = SpringPathOptimizer(kObject).optimize(two_points(), VectorXd::Zero(2), obs);
  for (Eigen::Index i = 0; i < 2; ++i) {
    const NetRepulsion ref = kObject.net_repulsion(obs, r.object_poses.row(i).transpose());
    EXPECT_EIGEN_NEAR(r.repulsion.row(i).transpose(), ref.force, 1e-14);
    EXPECT_NEAR(r.min_distance[i], ref.min_distance, 1e-12);
  }
  EXPECT_GE(r.active_points, 1);
}

TEST(CandidateLists, CoverWhileTheCullBoxStaysInsideTheMargin) {
  RowMatrixX2d pts(3, 2);
  pts << 0.1, 0.1, 2.0, 0.0, 0.5, -0.2;
  const PointGrid grid(pts, 0.5);
  detail::HitBuffer hits(grid.size());
  grid.for_each_in_box(Vector2d(-1, -1), Vector2d(1, 1), [&](const Vector2d& o, int index) {
    hits.push_back({index, o.x(), o.y()});
  });
  hits.sort_by_index();
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_EQ(hits.begin()[0].index, 0);
  EXPECT_EQ(hits.begin()[1].index, 2);
  detail::CandidateLists lists(1, detail::CullBox{1.0, 0.5}, 0.1, 0.1);
  const Vector2d e(1.0, 0.0);
  EXPECT_FALSE(lists.covers(0, Vector2d::Zero(), e));  // never built
  ASSERT_TRUE(lists.rebuild(0, hits, grid.size(), Vector2d::Zero(), e));
  EXPECT_TRUE(lists.covers(0, Vector2d(0.05, 0.0), e));
  EXPECT_FALSE(lists.covers(0, Vector2d(0.2, 0.0), e));                 // moved beyond the margin
  EXPECT_FALSE(lists.covers(0, Vector2d::Zero(), Vector2d(0.8, 0.6)));  // turned too far
  int listed = 0;
  lists.for_each_listed(0, Vector2d::Zero(), e, [&](const Vector2d&) { ++listed; });
  EXPECT_EQ(listed, 2);
}

TEST(OptimizerDriver, EachUpdateLowersTheLocalSpringEnergyWithoutAModel) {
  // The driver alone (model none): the backtracked spring step never raises the
  // local spring energy of the point it moves, and the sweeps smooth a zig-zag.
  RowMatrixX2d P(7, 2);
  for (int i = 0; i < 7; ++i) P.row(i) << 0.5 * i, (i % 2 ? 0.2 : -0.2);
  const VectorXd th = VectorXd::Constant(7, 0.1);
  VectorXd rest = VectorXd::Constant(6, 0.5);
  OptimizerSettings s;
  s.model = ObstacleModel::none;
  const RowMatrixX2d obs(0, 2);
  const std::optional<VectorXd> rp = rest, rq = rest;
  const PointsRef Pr(P), Or(obs);
  const Eigen::Ref<const VectorXd> tr(th);
  const detail::OptimizeCall call{kObject, s, Pr, tr, Or, rp, rq};
  detail::NoObstacleModel model(detail::ModelInputs{kObject, s, Or, Pr});
  detail::Driver<detail::NoObstacleModel> driver(call, model);
  const double e0 = driver.state().total_energy(s.k);
  for (int sweep = 0; sweep < 5; ++sweep)
    for (Eigen::Index i = 1; i + 1 < 7; ++i) {
      const detail::PathState& w = driver.state();
      const double before = w.local_energy(s.k, i, w.point(i), w.Qc[i]);
      driver.update(i);
      EXPECT_LE(w.local_energy(s.k, i, w.point(i), w.Qc[i]), before * (1 + 1e-12) + 1e-15) << "point " << i;
    }
  EXPECT_LT(driver.state().total_energy(s.k), 0.5 * e0);
}
