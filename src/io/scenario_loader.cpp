// The top level of a scenario file: format, metadata, the sections in the order
// the Python loader checked them (so the first error reported is the same), the
// cross-field rules with file key paths, and Scene::validate as the last word.
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hyperspring/io/scenario.hpp"
#include "io/scenario_parts.hpp"

namespace hyperspring::io {

namespace fs = std::filesystem;
using namespace detail;  // NOLINT: the loader's own helpers

namespace {

const std::vector<std::string> kTopKeys = {"format", "name", "description", "seed", "workspace", "obstacles",
                                           "prior_map", "object", "supports", "robots", "start", "goal", "path",
                                           "method", "sensor", "localization", "controller", "simulation",
                                           "expected", "quick"};
const std::vector<std::string> kMethods = {"hyperelliptic", "baseline", "none"};

std::string strip(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\n\r"), b = s.find_last_not_of(" \t\n\r");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

void read_supports(const Reader& r, const YAML::Node& v, ObjectSpec* obj) {
  const YAML::Node d = r.mapping(v, "supports", {"s1", "s2", "robot_distance"});
  const YAML::Node& cd = d;
  if (cd["robot_distance"]) {
    if (cd["s1"] || cd["s2"])
      r.fail_message("supports.robot_distance", "give either robot_distance or s1 and s2, not both");
    const double c = r.number(cd["robot_distance"], "supports.robot_distance", Range::positive());
    obj->s1 = -c / 2.0;
    obj->s2 = c / 2.0;
  } else if (cd["s1"] || cd["s2"]) {
    obj->s1 = r.number(cd["s1"], "supports.s1");
    obj->s2 = r.number(cd["s2"], "supports.s2");
  } else {  // the one default rule: ±(3/8)·L
    obj->s1 = -obj->length * ObjectSpec::kDefaultSupportFraction;
    obj->s2 = obj->length * ObjectSpec::kDefaultSupportFraction;
  }
  const double half = obj->length / 2.0;
  if (!(-half <= obj->s1 && obj->s1 < obj->s2 && obj->s2 <= half))
    r.fail_message("supports", "expected -L/2 <= s1 < s2 <= L/2 with L = " + fmt_g(obj->length) + " m, got {'s1': " +
                                   py_float(obj->s1) + ", 's2': " + py_float(obj->s2) + "}");
}

// path.planner with type se2 (the A* keys do not apply; the others are the A* planner's error).
void read_se2_planner(const Reader& r, const YAML::Node& cp, Se2PlannerSettings* s) {
  for (const char* key : {"clearance", "resolution", "diagonal", "shortcut", "unknown_is_occupied"})
    if (cp[key]) r.fail_message(std::string("path.planner.") + key, "applies to type astar, not se2");
  if (cp["planner"]) s->planner = r.choice(cp["planner"], "path.planner.planner", {"rrt_connect", "rrt_star"});
  if (cp["margin"]) s->margin = r.number(cp["margin"], "path.planner.margin", Range::non_negative());
  if (cp["iterations"]) s->iterations = r.integer(cp["iterations"], "path.planner.iterations", 1);
  if (cp["seed"]) s->seed = static_cast<std::uint64_t>(r.integer(cp["seed"], "path.planner.seed", 0));
  if (cp["range"]) s->range = r.number(cp["range"], "path.planner.range", Range::non_negative());
  if (cp["motion_tolerance"])
    s->motion_tolerance = r.number(cp["motion_tolerance"], "path.planner.motion_tolerance", Range::positive());
  if (cp["simplify"]) s->simplify = r.boolean(cp["simplify"], "path.planner.simplify");
  if (cp["time_limit"]) s->time_limit = r.number(cp["time_limit"], "path.planner.time_limit", Range::non_negative());
}

void read_path(const Reader& r, const YAML::Node& v, Scenario* sc) {
  const YAML::Node d = r.mapping(v, "path", {"points", "heading_rule", "waypoints", "planner"});
  const YAML::Node& cd = d;
  if (cd["points"]) sc->scene.path_points = r.integer(cd["points"], "path.points", 2);
  if (cd["heading_rule"])
    sc->scene.heading_rule = r.choice(cd["heading_rule"], "path.heading_rule", {"interpolate", "tangent"}) == "tangent"
                                 ? HeadingRule::tangent : HeadingRule::interpolate;
  if (cd["waypoints"] && cd["planner"])
    r.fail_message("path.planner", "give either path.waypoints or path.planner, not both");
  if (cd["waypoints"] && kind_of(cd["waypoints"]) != ScalarKind::null &&
      !(cd["waypoints"].IsSequence() && cd["waypoints"].size() == 0) &&
      !(kind_of(cd["waypoints"]) == ScalarKind::boolean && !as_bool(cd["waypoints"])))
    sc->scene.waypoints = r.points(cd["waypoints"], "path.waypoints", 0);
  if (!cd["planner"]) return;
  const YAML::Node p = r.mapping(cd["planner"], "path.planner",
                                 {"type", "clearance", "resolution", "diagonal", "shortcut", "unknown_is_occupied",
                                  "planner", "margin", "iterations", "seed", "range", "motion_tolerance", "simplify",
                                  "time_limit"},
                                 {"type"});
  const YAML::Node& cp = p;
  PathPlannerSpec spec;
  spec.type = r.choice(cp["type"], "path.planner.type", {"astar", "se2"});
  if (spec.type == "se2") {
    read_se2_planner(r, cp, &spec.se2);
    sc->planner = spec;
    return;
  }
  PlannerSettings& s = spec.settings;
  if (cp["clearance"]) s.clearance = r.number(cp["clearance"], "path.planner.clearance", Range::non_negative());
  if (cp["resolution"]) spec.resolution = r.number(cp["resolution"], "path.planner.resolution", Range::positive());
  if (cp["diagonal"]) s.diagonal = r.boolean(cp["diagonal"], "path.planner.diagonal");
  if (cp["shortcut"]) s.shortcut = r.boolean(cp["shortcut"], "path.planner.shortcut");
  if (cp["unknown_is_occupied"])
    s.unknown_is_occupied = r.boolean(cp["unknown_is_occupied"], "path.planner.unknown_is_occupied");
  sc->planner = spec;
}

void read_method(const Reader& r, const YAML::Node& v, Scenario* sc) {
  YAML::Node m = v;
  if (kind_of(v) == ScalarKind::string && v.IsScalar()) {
    m = YAML::Node(YAML::NodeType::Map);
    m["default"] = v;
  }
  const YAML::Node d = r.mapping(m, "method", {"default", "potential", "optimizer", "baseline"});
  const YAML::Node& cd = d;
  if (cd["default"]) sc->method = parse_method(r.choice(cd["default"], "method.default", kMethods));
  PotentialParams& p = sc->scene.potential;
  read_potential(r, cd["potential"], "method.potential", &p);
  if (p.d_max > p.d_min)
    r.fail_message("method.potential.d_max", "expected <= d_min = " + fmt_g(p.d_min) + ", got " + py_float(p.d_max));
  read_optimizer(r, cd["optimizer"], "method.optimizer", &sc->scene.optimizer);
  read_baseline(r, cd["baseline"], "method.baseline", &sc->scene.optimizer);
  sc->scene.optimizer.model = obstacle_model(sc->method);
}

void cross_checks(const Reader& r, const Scene& s) {
  const LaserSettings& l = s.laser;
  if ((l.beams - 1) * l.angle_increment >= 2.0 * kPi + 1e-9)
    r.fail_message("sensor.laser.angle_increment", "expected (beams - 1) * angle_increment < 2 pi with beams = " +
                                                       std::to_string(l.beams) + ", got " + py_float(l.angle_increment));
  if (l.range_min >= l.range_max)
    r.fail_message("sensor.laser.range_min",
                   "expected < range_max = " + fmt_g(l.range_max) + ", got " + py_float(l.range_min));
  const ControllerSettings& c = s.controller;
  if (c.cruise_speed > s.robot.max_speed)
    r.fail_message("controller.cruise_speed", "expected <= robots.max_speed = " + fmt_g(s.robot.max_speed) +
                                                  ", got " + py_float(c.cruise_speed));
  if (c.replan_rate > c.control_rate)
    r.fail_message("controller.replan_rate", "expected <= controller.control_rate = " + fmt_g(c.control_rate) +
                                                 ", got " + py_float(c.replan_rate));
  if (c.control_rate > s.simulation.physics_rate)
    r.fail_message("controller.control_rate", "expected <= simulation.physics_rate = " +
                                                  fmt_g(s.simulation.physics_rate) + ", got " + py_float(c.control_rate));
}

void read_expected(const Reader& r, const YAML::Node& v, Scenario* sc) {
  const YAML::Node d = r.mapping(v, "expected", kMethods);
  for (const auto& kv : d) {
    const std::string m = kv.first.Scalar(), path = "expected." + m;
    const YAML::Node e = r.mapping(kv.second, path, {"collided", "reached_goal", "optimize_collision_free", "note"});
    const YAML::Node& ce = e;
    Expected x;
    if (ce["note"]) x.note = strip(r.string(ce["note"], join(path, "note"), "a string"));
    if (ce["collided"]) x.collided = r.boolean(ce["collided"], join(path, "collided"));
    if (ce["reached_goal"]) x.reached_goal = r.boolean(ce["reached_goal"], join(path, "reached_goal"));
    if (ce["optimize_collision_free"])
      x.optimize_collision_free = r.boolean(ce["optimize_collision_free"], join(path, "optimize_collision_free"));
    sc->expected[m] = x;
  }
}

void read_quick(const Reader& r, const YAML::Node& v, Scenario* sc) {
  const YAML::Node d = r.mapping(v, "quick", {"laser", "optimizer", "controller", "simulation"});
  const YAML::Node& cd = d;
  QuickOverrides& q = sc->quick;
  q.laser = sc->scene.laser;
  q.optimizer = sc->scene.optimizer;
  q.controller = sc->scene.controller;
  q.simulation = sc->scene.simulation;
  if (cd["laser"]) read_laser(r, cd["laser"], "quick.laser", &q.laser, &q.keys["laser"]);
  if (cd["optimizer"]) read_optimizer(r, cd["optimizer"], "quick.optimizer", &q.optimizer, &q.keys["optimizer"]);
  if (cd["controller"]) read_controller(r, cd["controller"], "quick.controller", &q.controller, &q.keys["controller"]);
  if (cd["simulation"]) read_simulation(r, cd["simulation"], "quick.simulation", &q.simulation, &q.keys["simulation"]);
}

Scenario parse_document(const Reader& r, const YAML::Node& raw) {
  const YAML::Node d = r.mapping(raw, "", kTopKeys, {"format", "name", "obstacles", "start", "goal"});
  const YAML::Node& cd = d;
  if (!(kind_of(cd["format"]) == ScalarKind::string && cd["format"].IsScalar() && cd["format"].Scalar() == kScenarioFormat))
    r.fail("format", std::string("'") + kScenarioFormat + "'", cd["format"]);
  Scenario sc;
  sc.source = r.source();
  sc.base_dir = r.base_dir();
  sc.name = r.string(cd["name"], "name", "a non-empty string");
  if (sc.name.empty()) r.fail("name", "a non-empty string", cd["name"]);
  if (cd["description"] && kind_of(cd["description"]) != ScalarKind::null)
    sc.description = strip(r.string(cd["description"], "description", "a string"));
  if (cd["seed"]) sc.scene.seed = static_cast<std::uint64_t>(r.integer(cd["seed"], "seed", 0));
  Scene& s = sc.scene;
  read_workspace(r, cd["workspace"], "workspace", &s.workspace);
  read_object(r, cd["object"], "object", &s.object);
  read_robot(r, cd["robots"], "robots", &s.robot);
  read_localization(r, cd["localization"], "localization", &s.localization);
  read_controller(r, cd["controller"], "controller", &s.controller);
  read_simulation(r, cd["simulation"], "simulation", &s.simulation);
  if (!(s.workspace.upper.x() > s.workspace.lower.x() && s.workspace.upper.y() > s.workspace.lower.y()))
    r.fail_message("workspace.upper", "expected a corner above and right of workspace.lower [" +
                                          py_float(s.workspace.lower.x()) + ", " + py_float(s.workspace.lower.y()) +
                                          "], got [" + py_float(s.workspace.upper.x()) + ", " +
                                          py_float(s.workspace.upper.y()) + "]");
  read_obstacle_set(r, cd["obstacles"], "obstacles", &s.obstacles, &sc.obstacle_maps);
  read_prior_map(r, cd["prior_map"], s.obstacles, sc.obstacle_maps, &s.prior_map, &sc.prior_maps);
  read_supports(r, cd["supports"], &s.object);
  s.start = r.pose(cd["start"], "start");
  s.goal = r.pose(cd["goal"], "goal");
  read_path(r, cd["path"], &sc);
  read_method(r, cd["method"], &sc);
  s.potential = s.potential_params();  // L, H, s1, s2 from the object (Scene ignores them; kept consistent)
  const YAML::Node sensor = r.mapping(cd["sensor"], "sensor", {"laser"});
  const YAML::Node& csensor = sensor;
  read_laser(r, csensor["laser"], "sensor.laser", &s.laser);
  cross_checks(r, s);
  read_expected(r, cd["expected"], &sc);
  read_quick(r, cd["quick"], &sc);
  try {
    s.validate();
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(r.source() + ": " + e.what());
  }
  return sc;
}

}  // namespace

Scenario parse_scenario(const std::string& yaml_text, const std::string& source, const std::string& base_dir) {
  YAML::Node raw;
  try {
    raw = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source + ": not valid YAML: " + e.what());
  }
  return parse_document(Reader(source, base_dir), raw);
}

Scenario load_scenario(const std::string& path) {
  if (!fs::is_regular_file(path)) throw ScenarioError(path + ": scenario file does not exist");
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) throw ScenarioError(path + ": cannot read the scenario file");
  const fs::path p(path);
  return parse_scenario(text.str(), p.filename().string(), fs::weakly_canonical(fs::absolute(p)).parent_path().string());
}

}  // namespace hyperspring::io
