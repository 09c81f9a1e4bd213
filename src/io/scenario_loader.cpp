// The top level of a scenario file: format, metadata and the sections (structure
// and types only), then the C++ validation of what was filled: Scene::validate,
// the planner's settings and the scene with the quick overrides applied. Their
// messages name the file's key paths; the loader prefixes the file name.
#include <filesystem>
#include <cstdio>
#include <fstream>
#include <system_error>
#include <sstream>

#include "hyperspring/io/profile.hpp"
#include "hyperspring/io/scenario.hpp"
#include "io/scenario_parts.hpp"
#include "common/field_checks.hpp"
#include "io/field_reader.hpp"
#include "io/yaml_limits.hpp"
#include "method/model_registry.hpp"
#include "planning/planner_fields.hpp"
#include "planning/se2_fields.hpp"
#include "sim/scene_validation.hpp"

namespace hyperspring::io {

namespace fs = std::filesystem;
using namespace detail;  // NOLINT: the loader's own helpers

namespace {

const std::vector<std::string> kTopKeys = {"format", "name", "description", "seed", "workspace", "obstacles",
                                           "prior_map", "object", "supports", "robots", "start", "goal", "path",
                                           "method", "sensor", "localization", "controller", "simulation",
                                           "expected", "quick", "realistic", "faults", "safety",
                                           "separation", "mover_tracking"};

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
    // The file format's own rule (robot_distance is no Scene field): it must give s1 < s2.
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
}

// The keys of path.planner that are a planner type's declared fields (PlannerSettings for astar,
// Se2PlannerSettings for se2), beside `type` and the raster's `resolution`.
template <class T>
std::vector<std::string> section_keys() {
  std::vector<std::string> out;
  fields::for_each_field<T>([&](const auto& f) {
    if (f.in_section()) out.emplace_back(f.name);
  });
  return out;
}

// path.planner of one type: a key of the other type only is an error naming the type it applies to.
template <class T>
void read_planner(const Reader& r, const YAML::Node& cp, const std::string& type, const std::string& other,
                  const std::vector<std::string>& other_keys, T* out) {
  const std::vector<std::string> own = section_keys<T>();
  for (const std::string& key : other_keys)
    if (cp[key] && std::find(own.begin(), own.end(), key) == own.end())
      r.fail_message("path.planner." + key, "applies to type " + other + ", not " + type);
  std::vector<std::string> rest = other_keys;
  rest.insert(rest.end(), {"type", "resolution"});
  read_section(r, without_keys(cp, rest), "path.planner", out);
}

void read_path(const Reader& r, const YAML::Node& v, Scenario* sc) {
  const YAML::Node d = r.mapping(v, "path", {"points", "spacing", "heading_rule", "waypoints", "planner"});
  const YAML::Node& cd = d;
  if (cd["points"]) sc->scene.path_points = r.integer(cd["points"], "path.points");
  if (cd["points"] && cd["spacing"])
    r.fail_message("path.spacing", "give either path.points or path.spacing, not both");
  if (cd["spacing"]) sc->path_spacing = r.number(cd["spacing"], "path.spacing", Range::positive());
  if (cd["heading_rule"])
    fields::enum_from_name(r.choice(cd["heading_rule"], "path.heading_rule", fields::enum_names<HeadingRule>()),
                           &sc->scene.heading_rule);
  if (cd["waypoints"] && cd["planner"])
    r.fail_message("path.planner", "give either path.waypoints or path.planner, not both");
  if (cd["waypoints"] && kind_of(cd["waypoints"]) != ScalarKind::null &&
      !(cd["waypoints"].IsSequence() && cd["waypoints"].size() == 0) &&
      !(kind_of(cd["waypoints"]) == ScalarKind::boolean && !as_bool(cd["waypoints"])))
    sc->scene.waypoints = r.points(cd["waypoints"], "path.waypoints", 0);
  if (!cd["planner"]) return;
  const std::vector<std::string> astar = section_keys<PlannerSettings>(), se2 = section_keys<Se2PlannerSettings>();
  std::vector<std::string> keys = {"type", "resolution"};
  keys.insert(keys.end(), astar.begin(), astar.end());
  for (const std::string& k : se2)
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  const YAML::Node p = r.mapping(cd["planner"], "path.planner", keys, {"type"});
  const YAML::Node& cp = p;
  PathPlannerSpec spec;
  spec.type = r.choice(cp["type"], "path.planner.type", {"astar", "se2"});
  if (spec.type == "se2") {
    if (cd["spacing"])
      r.fail_message("path.spacing", "applies to waypoints and the astar planner; se2 gives path.points poses");
    if (cp["resolution"]) r.fail_message("path.planner.resolution", "applies to type astar, not se2");
    read_planner(r, cp, "se2", "astar", astar, &spec.se2);
    sc->planner = spec;
    return;
  }
  // The raster cell size is the planner section's own (no settings struct validates it before rasterize).
  if (cp["resolution"]) spec.resolution = r.number(cp["resolution"], "path.planner.resolution", Range::positive());
  read_planner(r, cp, "astar", "se2", se2, &spec.settings);
  sc->planner = spec;
  if (!cd["points"] && !cd["spacing"]) sc->path_spacing = 8.0 / 30.0;  // the paper's 30 points on 8 m
}

// method.profile (docs/tuning.md): a coefficient profile file, relative to the scenario file. Its
// coefficients are applied to the scene; a key also given in the file's method section is an
// error (one place for each value), as is a method.default other than the profile's method.
void read_method_profile(const Reader& r, const YAML::Node& cd, Scenario* sc) {
  const std::string given = r.string(cd["profile"], "method.profile", "a profile file name");
  const fs::path file = fs::path(given).is_absolute() ? fs::path(given) : fs::path(r.base_dir()) / given;
  CoefficientProfile profile;
  try {
    profile = load_profile(file.string());
  } catch (const ScenarioError& e) {
    r.fail_message("method.profile", e.what());
  }
  if (cd["default"] && cd["default"].Scalar() != profile.method)
    r.fail_message("method.default", "is " + cd["default"].Scalar() + " but the profile " + given + " is for " +
                                         profile.method);
  for (const std::string& key : profile.keys) {
    const std::string sec = key.substr(0, key.find('.')), field = key.substr(key.find('.') + 1);
    const YAML::Node section = cd[sec];
    if (section && section.IsMap() && static_cast<const YAML::Node&>(section)[field])
      r.fail_message("method." + key, "is also set by the profile " + given + "; give it in one place");
  }
  profile.apply(&sc->scene);
  sc->method = profile.method;
  sc->profile_file = profile.file;
}

// `method.optimizer.model_name`, the former key of the model's selector, names an obstacle model:
// the method whose model it is becomes the default (over method.default, as it did). Returns the
// section without it.
YAML::Node without_model_name(const Reader& r, const YAML::Node& v, Scenario* sc) {
  if (!v || !v.IsMap() || !v["model_name"]) return v;
  const std::vector<std::string>& models = hyperspring::detail::model_registry().names();
  sc->method = method_for_model(r.choice(v["model_name"], "method.optimizer.model_name", models)).name;
  return without_keys(v, {"model_name"});
}

void read_method(const Reader& r, const YAML::Node& v, Scenario* sc) {
  // `method: NAME` is `method: {default: NAME}`: a fresh mapping (assigning to a YAML::Node
  // that shares `v` would rewrite `v` itself into a mapping that contains itself).
  const bool named = kind_of(v) == ScalarKind::string && v.IsScalar();  // (kind_of first: `v` may be undefined)
  YAML::Node m = named ? YAML::Node(YAML::NodeType::Map) : v;
  if (named) m["default"] = v.Scalar();
  const YAML::Node d =
      r.mapping(m, "method", {"default", "potential", "optimizer", "baseline", "adaptive", "profile"});
  const YAML::Node& cd = d;
  if (cd["default"]) sc->method = r.choice(cd["default"], "method.default", method_names());
  PotentialParams& p = sc->scene.potential;
  read_potential(r, cd["potential"], "method.potential", &p);
  read_optimizer(r, without_model_name(r, cd["optimizer"], sc), "method.optimizer", &sc->scene.optimizer);
  read_baseline(r, cd["baseline"], "method.baseline", &sc->scene.optimizer);
  read_adaptive(r, cd["adaptive"], "method.adaptive", &sc->scene.optimizer.adaptive, nullptr, true);
  sc->scene.optimizer.adaptive.robot_radius = sc->scene.robot.radius;  // the self-check's discs (robots.radius)
  if (cd["profile"]) read_method_profile(r, cd, sc);
  sc->scene.optimizer.model = method_info(sc->method).model;
}

void read_expected(const Reader& r, const YAML::Node& v, Scenario* sc) {
  const YAML::Node d = r.mapping(v, "expected", method_names());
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

// Drift and laser noise of a realistic run, on top of the full and the quick laser.
void read_realistic(const Reader& r, const YAML::Node& v, Scenario* sc) {
  const YAML::Node d = r.mapping(v, "realistic", {"laser", "localization"});
  const YAML::Node& cd = d;
  RealisticOverrides& q = sc->realistic;
  q.laser = sc->scene.laser;
  q.quick_laser = sc->quick.laser;
  q.localization = sc->scene.localization;
  if (cd["laser"]) {
    read_laser(r, cd["laser"], "realistic.laser", &q.laser, &q.keys["laser"]);
    read_laser(r, cd["laser"], "realistic.laser", &q.quick_laser, nullptr);
  }
  if (cd["localization"]) {
    read_localization(r, cd["localization"], "realistic.localization", &q.localization);
    for (const auto& kv : cd["localization"]) q.keys["localization"].push_back(kv.first.as<std::string>());
  }
}

// Runs a C++ validation, turning its std::invalid_argument into the file's ScenarioError.
template <class F>
void validated(const Reader& r, const std::string& prefix, F&& check) {
  try {
    check();
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(r.source() + ": " + prefix + e.what());
  }
}

// The C++ validation of everything the file filled: the scene, the planner's settings (their
// messages start with the field's name) and the scene with the quick overrides applied.
void validate_scenario(const Reader& r, const Scenario& sc) {
  validated(r, "", [&] { sc.scene.validate(); });
  if (sc.planner) {
    PlannerSettings settings = sc.planner->settings;
    settings.points = sc.scene.path_points;
    validated(r, "path.planner.", [&] { settings.validate(); });
    validated(r, "path.planner.", [&] { fields::check_bounds(sc.planner->se2, ""); });  // its declared ranges
  }
  const QuickOverrides& q = sc.quick;
  if (q.keys.empty()) return;
  Scene quick = sc.scene;
  quick.laser = q.laser;
  quick.optimizer = q.optimizer;
  quick.controller = q.controller;
  quick.simulation = q.simulation;
  hyperspring::detail::SceneKeys keys;  // a section the file overrides is named by its quick key path
  if (q.keys.count("laser")) keys.laser = "quick.laser";
  if (q.keys.count("optimizer")) keys.optimizer = "quick.optimizer";
  if (q.keys.count("controller")) keys.controller = "quick.controller";
  if (q.keys.count("simulation")) keys.simulation = "quick.simulation";
  validated(r, "", [&] { hyperspring::detail::validate_scene(quick, keys); });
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
  for (const char ch : sc.name)
    if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7F)
      r.fail_message("name", "must not contain control characters (a NUL byte, a line break, ...): it names "
                             "output folders and figure titles");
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
  read_expected(r, cd["expected"], &sc);
  read_quick(r, cd["quick"], &sc);
  read_realistic(r, cd["realistic"], &sc);
  read_faults(r, cd["faults"], &s.faults);
  read_safety(r, cd["safety"], &s.safety);
  if (cd["obstacles"].IsMap()) read_movers(r, cd["obstacles"]["movers"], &s.movers);
  read_separation(r, cd["separation"], &s.separation);
  read_mover_tracking(r, cd["mover_tracking"], &s.mover_tracking);
  validate_scenario(r, sc);
  return sc;
}

}  // namespace

namespace {

/// Throws ScenarioError naming the first byte that is not part of valid UTF-8 (the file's
/// text reaches Python as str, and YAML 1.2 is Unicode text).
void require_utf8(const std::string& text, const std::string& source) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  std::size_t line = 1;
  for (std::size_t i = 0; i < n;) {
    const unsigned char c = s[i];
    const std::size_t len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    bool ok = len > 0 && i + len <= n && !(len == 2 && c < 0xC2) && !(len == 4 && c > 0xF4);
    for (std::size_t k = 1; ok && k < len; ++k) ok = (s[i + k] & 0xC0) == 0x80;
    if (ok && len == 3) ok = !(c == 0xE0 && s[i + 1] < 0xA0) && !(c == 0xED && s[i + 1] >= 0xA0);
    if (ok && len == 4) ok = !(c == 0xF0 && s[i + 1] < 0x90) && !(c == 0xF4 && s[i + 1] >= 0x90);
    if (!ok) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned>(c));
      throw ScenarioError(source + ": not UTF-8 text (invalid byte " + hex + " on line " + std::to_string(line) +
                          "); save the scenario file as UTF-8");
    }
    if (c == '\n') ++line;
    i += len;
  }
}

/// Why `path` cannot be read as a scenario file, or "" if it is a regular file.
std::string unreadable_reason(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec == std::errc::too_many_symbolic_link_levels) return "is a symbolic link loop (too many levels of symbolic links)";
  if (ec && ec != std::errc::no_such_file_or_directory) return "cannot be read (" + ec.message() + ")";
  if (!fs::exists(st)) {
    std::error_code lec;
    if (fs::is_symlink(fs::symlink_status(path, lec))) return "is a broken symbolic link (its target does not exist)";
    return "scenario file does not exist";
  }
  if (fs::is_directory(st)) return "is a directory, not a scenario file";
  if (!fs::is_regular_file(st)) return "is not a regular file";
  return "";
}

}  // namespace

Scenario parse_scenario(const std::string& yaml_text, const std::string& source, const std::string& base_dir) {
  require_utf8(yaml_text, source);
  YAML::Node raw;
  try {
    raw = detail::load_bounded(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source + ": not valid YAML: " + e.what());
  } catch (const detail::YamlLimitExceeded& e) {
    throw ScenarioError(source + ": " + e.what());
  }
  return parse_document(Reader(source, base_dir), raw);
}

Scenario load_scenario(const std::string& path) {
  if (const std::string why = unreadable_reason(path); !why.empty()) throw ScenarioError(path + ": " + why);
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) throw ScenarioError(path + ": cannot read the scenario file");
  const fs::path p(path);
  return parse_scenario(text.str(), p.filename().string(), fs::weakly_canonical(fs::absolute(p)).parent_path().string());
}

}  // namespace hyperspring::io
