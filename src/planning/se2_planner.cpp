// SE(2) planning of the carried system with OMPL (se2_planner.hpp). OMPL is seen only in
// this file. Determinism: OMPL seeds every RNG instance from one process-wide generator,
// so a call's randomness would depend on what ran before it. Here every random draw that
// shapes the path comes from instances seeded from Se2PlannerSettings::seed: the state
// samplers (our own, seeded per allocation), the planner's own RNG and the simplifier's
// (through small subclasses, RNG::setLocalSeed). The planners' nearest-neighbour
// structure (GNAT) draws its pivots unseeded; that changes its layout, never its exact
// answers. The budget is a count of termination-condition evaluations, not wall time.
#include "hyperspring/planning/se2_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "common/validation.hpp"
#include "planning/se2_clearance.hpp"
#include "planning/se2_fields.hpp"
#include "planning/se2_resample.hpp"

#if HYPERSPRING_WITH_OMPL
#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include "planning/se2_planners.hpp"
#endif

namespace hyperspring {

namespace {

[[maybe_unused]] void validate(const Se2System& sys, const Se2PlannerSettings& s, const Pose2& start, const Pose2& goal) {
  require_positive("system.length", sys.length);
  require_positive("system.width", sys.width);
  require_finite("system.s1", sys.s1);
  require_finite("system.s2", sys.s2);
  if (!(sys.s1 < sys.s2)) throw_invalid("system.s1 must be < system.s2, got " + format_value(sys.s1) + " >= " + format_value(sys.s2));
  require_positive("system.robot_radius", sys.robot_radius);
  const std::vector<std::string>& planners = detail::se2_planner_names();
  if (std::find(planners.begin(), planners.end(), s.planner) == planners.end()) {
    std::string known;
    for (const std::string& n : planners) known += (known.empty() ? "" : ", ") + n;
    throw_invalid("settings.planner must be one of " + known + ", got '" + s.planner + "'");
  }
  require_non_negative("settings.margin", s.margin);
  require_positive("settings.motion_tolerance", s.motion_tolerance);
  if (s.iterations < 1) throw_invalid("settings.iterations must be >= 1, got " + std::to_string(s.iterations));
  require_non_negative("settings.time_limit", s.time_limit);
  require_non_negative("settings.range", s.range);
  require_positive("settings.goal_tolerance", s.goal_tolerance);
  if (s.points < 2) throw_invalid("settings.points must be >= 2, got " + std::to_string(s.points));
  if (!s.lower.allFinite() || !s.upper.allFinite() || !(s.upper.x() > s.lower.x()) || !(s.upper.y() > s.lower.y()))
    throw_invalid("settings.lower must be finite and below settings.upper in x and y");
  require_finite_pose("start", start);
  require_finite_pose("goal", goal);
  for (const auto& [name, p] : {std::pair<const char*, const Pose2*>{"start", &start}, {"goal", &goal}})
    if (p->x() < s.lower.x() || p->x() > s.upper.x() || p->y() < s.lower.y() || p->y() > s.upper.y())
      throw_invalid(std::string(name) + " centre (" + format_value(p->x()) + ", " + format_value(p->y()) +
                    ") lies outside settings.lower/upper");
}

}  // namespace

double se2_system_clearance(const Obstacles& obstacles, const Se2System& system, const Pose2& pose) {
  validate_obstacles(obstacles);
  require_finite_pose("pose", pose);
  const Vector2d c = pose.head<2>();
  detail::Se2Clearance field(obstacles, system, c, c + Vector2d(1e-9, 1e-9), std::numeric_limits<double>::infinity());
  return field.clearance(pose);
}

double se2_path_clearance(const Obstacles& obstacles, const Se2System& system, const PosesRef& poses,
                          double tolerance) {
  validate_obstacles(obstacles);
  require_positive("tolerance", tolerance);
  if (poses.rows() < 1) throw_invalid("poses must be N×3 with N >= 1, got 0 rows");
  for (Eigen::Index i = 0; i < poses.rows(); ++i) require_finite_pose("poses", poses.row(i).transpose());
  // One cell holding every obstacle: exact answers, culled by bounding circles only.
  const Vector2d lo = poses.row(0).head<2>().transpose();
  const detail::Se2Clearance field(obstacles, system, lo, lo + Vector2d(1e-9, 1e-9), std::numeric_limits<double>::infinity());
  double best = field.clearance(poses.row(0).transpose());
  for (Eigen::Index i = 0; i + 1 < poses.rows(); ++i) {
    const Pose2 a = poses.row(i).transpose(), b = poses.row(i + 1).transpose();
    const double d = (b.head<2>() - a.head<2>()).norm() + field.reach() * std::abs(b.z() - a.z());
    const int m = std::max(1, static_cast<int>(std::ceil(d / tolerance)));
    for (int k = 1; k <= m; ++k) best = std::min(best, field.clearance(a + (static_cast<double>(k) / m) * (b - a)));
  }
  return best;
}

#if HYPERSPRING_WITH_OMPL

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

std::uint_fast32_t mix_seed(std::uint64_t seed, std::uint64_t k) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (k + 1);  // splitmix64
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return static_cast<std::uint_fast32_t>(z % 4294967291ULL) + 1;  // OMPL wants a seed > 0
}

/// Uniform SE(2) samples from an instance seeded by us.
class SeededSe2Sampler : public ob::StateSampler {
 public:
  SeededSe2Sampler(const ob::StateSpace* space, std::uint_fast32_t seed) : ob::StateSampler(space) { rng_.setLocalSeed(seed); }
  void sampleUniform(ob::State* state) override {
    const auto& b = space_->as<ob::SE2StateSpace>()->getBounds();
    auto* s = state->as<ob::SE2StateSpace::StateType>();
    s->setXY(rng_.uniformReal(b.low[0], b.high[0]), rng_.uniformReal(b.low[1], b.high[1]));
    s->setYaw(rng_.uniformReal(-kPi, kPi));
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double d) override {
    const auto* n = near->as<ob::SE2StateSpace::StateType>();
    auto* s = state->as<ob::SE2StateSpace::StateType>();
    s->setXY(n->getX() + rng_.uniformReal(-d, d), n->getY() + rng_.uniformReal(-d, d));
    s->setYaw(n->getYaw() + rng_.uniformReal(-d, d));
    space_->enforceBounds(state);
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double sd) override {
    const auto* n = mean->as<ob::SE2StateSpace::StateType>();
    auto* s = state->as<ob::SE2StateSpace::StateType>();
    s->setXY(n->getX() + rng_.gaussian(0.0, sd), n->getY() + rng_.gaussian(0.0, sd));
    s->setYaw(n->getYaw() + rng_.gaussian(0.0, sd));
    space_->enforceBounds(state);
  }
};

class SeededRRTConnect : public og::RRTConnect {
 public:
  SeededRRTConnect(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed) : og::RRTConnect(si) { rng_.setLocalSeed(seed); }
};
class SeededRRTstar : public og::RRTstar {
 public:
  SeededRRTstar(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed) : og::RRTstar(si) { rng_.setLocalSeed(seed); }
};
class SeededSimplifier : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed) : og::PathSimplifier(si) { rng_.setLocalSeed(seed); }
};

Pose2 pose_of(const ob::State* state) {
  const auto* s = state->as<ob::SE2StateSpace::StateType>();
  return Pose2(s->getX(), s->getY(), s->getYaw());
}

class Validity : public ob::StateValidityChecker {
 public:
  Validity(const ob::SpaceInformationPtr& si, const detail::Se2Clearance& field, double margin)
      : ob::StateValidityChecker(si), field_(field), margin_(margin) {}
  bool isValid(const ob::State* state) const override { return field_.clearance(pose_of(state)) >= margin_; }
  double clearance(const ob::State* state) const override { return field_.clearance(pose_of(state)); }

 private:
  const detail::Se2Clearance& field_;
  double margin_;
};

/// Motions checked with the certificate's displacement bound (Se2Clearance::sweep).
class Motion : public ob::MotionValidator {
 public:
  Motion(const ob::SpaceInformationPtr& si, const detail::Se2Clearance& field, double margin, double tol)
      : ob::MotionValidator(si), field_(field), margin_(margin), tol_(tol) {}
  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    const bool ok = field_.sweep(pose_of(a), pose_of(b), margin_, tol_, nullptr, nullptr);
    (ok ? valid_ : invalid_)++;
    return ok;
  }
  bool checkMotion(const ob::State* a, const ob::State* b, std::pair<ob::State*, double>& last) const override {
    double t = 0.0;
    const bool ok = field_.sweep(pose_of(a), pose_of(b), margin_, tol_, &t, nullptr);
    (ok ? valid_ : invalid_)++;
    if (!ok) {
      last.second = t;
      if (last.first) si_->getStateSpace()->interpolate(a, b, t, last.first);
    }
    return ok;
  }

 private:
  const detail::Se2Clearance& field_;
  double margin_, tol_;
};

template <class Planner>
ob::PlannerPtr make_seeded(const ob::SpaceInformationPtr& si, const Se2PlannerSettings& s, std::uint_fast32_t seed) {
  auto p = std::make_shared<Planner>(si, seed);
  if (s.range > 0.0) p->setRange(s.range);
  return p;
}

}  // namespace

namespace detail {
namespace {

Registry<Se2PlannerEntry>& se2_planners() {
  static Registry<Se2PlannerEntry> registry = [] {
    Registry<Se2PlannerEntry> r("SE(2) planner");
    r.add({"rrt_connect", "first solution (bidirectional RRT)", &make_seeded<SeededRRTConnect>, true});
    r.add({"rrt_star", "keeps the shortest path until the budget ends", &make_seeded<SeededRRTstar>, false});
    return r;
  }();
  return registry;
}

}  // namespace

const Registry<Se2PlannerEntry>& se2_planner_registry() { return se2_planners(); }

const Se2PlannerEntry& register_se2_planner(Se2PlannerEntry entry) {
  if (!entry.make) throw std::invalid_argument("SE(2) planner '" + entry.name + "': a factory is required");
  return se2_planners().add(std::move(entry));
}

const std::vector<std::string>& se2_planner_names() { return se2_planners().names(); }

}  // namespace detail

namespace {

ob::PlannerPtr make_planner(const ob::SpaceInformationPtr& si, const Se2PlannerSettings& s) {
  return detail::se2_planner_registry().get(s.planner, "settings.planner").make(si, s, mix_seed(s.seed, 1000));
}

ob::SpaceInformationPtr make_space(const detail::Se2Clearance& field, const Se2PlannerSettings& s) {
  auto space = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, s.lower.x());
  bounds.setLow(1, s.lower.y());
  bounds.setHigh(0, s.upper.x());
  bounds.setHigh(1, s.upper.y());
  space->setBounds(bounds);
  // Distance = |Δc| + reach·|Δθ|: the displacement bound the motion check uses.
  space->setSubspaceWeight(0, 1.0);
  space->setSubspaceWeight(1, field.reach());
  auto counter = std::make_shared<std::uint64_t>(0);
  const std::uint64_t seed = s.seed;
  space->setStateSamplerAllocator([counter, seed](const ob::StateSpace* sp) -> ob::StateSamplerPtr {
    return std::make_shared<SeededSe2Sampler>(sp, mix_seed(seed, (*counter)++));
  });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<Validity>(si, field, s.margin));
  si->setMotionValidator(std::make_shared<Motion>(si, field, s.margin, s.motion_tolerance));
  si->setup();
  return si;
}

void set_pose(ob::State* state, const Pose2& p) {
  auto* s = state->as<ob::SE2StateSpace::StateType>();
  s->setXY(p.x(), p.y());
  s->setYaw(std::remainder(p.z(), 2.0 * kPi));
}

/// Vertices of the planner's path, θ continuous from the start's exact heading.
PoseMatrix path_poses(const og::PathGeometric& path, const Pose2& start, const Pose2& goal) {
  const std::size_t n = path.getStateCount();
  PoseMatrix out(static_cast<Eigen::Index>(n), 3);
  Pose2 prev = start;
  for (std::size_t i = 0; i < n; ++i) {
    Pose2 p = pose_of(path.getState(i));
    p.z() = prev.z() + std::remainder(p.z() - prev.z(), 2.0 * kPi);
    if (i == 0) p = start;
    if (i + 1 == n) p.head<2>() = goal.head<2>();
    out.row(static_cast<Eigen::Index>(i)) = p.transpose();
    prev = p;
  }
  return out;
}

}  // namespace

bool se2_planner_available() { return true; }

Se2PlanResult plan_se2(const Obstacles& obstacles, const Se2System& system, const Pose2& start, const Pose2& goal,
                       const Se2PlannerSettings& settings) {
  const auto t0 = std::chrono::steady_clock::now();
  validate(system, settings, start, goal);
  validate_obstacles(obstacles);
  const detail::Se2Clearance field(obstacles, system, settings.lower, settings.upper);
  for (const auto& [name, p] : {std::pair<const char*, const Pose2*>{"start", &start}, {"goal", &goal}}) {
    const double c = field.clearance(*p);
    if (c < settings.margin)
      throw_invalid(std::string(name) + ": the object and robots have clearance " + format_value(c) +
                    " m there, less than settings.margin = " + format_value(settings.margin) + " m");
  }
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const ob::SpaceInformationPtr si = make_space(field, settings);
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<ob::SE2StateSpace> s0(si->getStateSpace()), s1(si->getStateSpace());
  set_pose(s0.get(), start);
  set_pose(s1.get(), goal);
  pdef->setStartAndGoalStates(s0, s1, settings.goal_tolerance);
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  objective->setCostThreshold(ob::Cost(0.0));  // never satisfied: RRT* spends its whole budget
  pdef->setOptimizationObjective(objective);

  ob::PlannerPtr planner = make_planner(si, settings);
  planner->setProblemDefinition(pdef);
  planner->setup();
  Se2PlanResult result;
  bool timed_out = false;
  const ob::PlannerTerminationCondition ptc([&] {
    if (++result.iterations > settings.iterations) return true;
    if (settings.time_limit > 0.0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > settings.time_limit)
      return timed_out = true;
    return false;
  });
  planner->solve(ptc);
  result.iterations = std::min(result.iterations, settings.iterations);
  result.solved = pdef->hasExactSolution();
  result.termination = timed_out ? "time" : (result.solved && detail::se2_planner_registry().get(settings.planner, "settings.planner").stops_at_first_solution
                                         ? "solved" : "iterations");
  if (result.solved) {
    og::PathGeometric path(*pdef->getSolutionPath()->as<og::PathGeometric>());
    if (settings.simplify) {
      SeededSimplifier simplifier(si, mix_seed(settings.seed, 2000));
      simplifier.reduceVertices(path);
      simplifier.shortcutPath(path);
      simplifier.collapseCloseVertices(path);
    }
    result.raw_path = detail::greedy_shortcut(path_poses(path, start, goal), field, settings);
    detail::fill_output(result, field, system, settings);
  }
  result.states_checked = field.evaluations();
  result.planning_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

#else  // built without OMPL

bool se2_planner_available() { return false; }

namespace detail {
// The built-in names, so that scenario files stay readable (plan_se2 itself refuses to run).
const std::vector<std::string>& se2_planner_names() {
  static const std::vector<std::string> names = {"rrt_connect", "rrt_star"};
  return names;
}
}  // namespace detail

Se2PlanResult plan_se2(const Obstacles&, const Se2System&, const Pose2&, const Pose2&, const Se2PlannerSettings&) {
  throw std::runtime_error("plan_se2: hyperspring was built without OMPL (CMake option HYPERSPRING_WITH_OMPL)");
}

#endif

}  // namespace hyperspring
