// The flat settings sections of a scenario file. Each key's check is the file
// format's (docs/scenarios.md); the defaults are the structs' own. Cross-field
// rules (d_max ≤ d_min, rates, speeds) are checked by the top level and, again
// as the final authority, by Scene::validate.
#include <functional>
#include <optional>

#include "io/scenario_parts.hpp"

namespace hyperspring::io::detail {

namespace {

template <class T>
struct Field {
  const char* key;
  std::function<void(const Reader&, const YAML::Node&, const std::string&, T*)> set;
};

template <class T>
void section(const Reader& r, const YAML::Node& raw, const std::string& path, const std::vector<Field<T>>& fields,
             T* out, std::vector<std::string>* given) {
  std::vector<std::string> keys;
  for (const Field<T>& f : fields) keys.push_back(f.key);
  const YAML::Node d = r.mapping(raw, path, keys);
  const YAML::Node& cd = d;
  for (const Field<T>& f : fields) {
    if (!cd[f.key]) continue;
    f.set(r, cd[f.key], join(path, f.key), out);
    if (given) given->push_back(f.key);
  }
}

#define HS_NUM(T, field, range) \
  Field<T> { #field, [](const Reader& r, const YAML::Node& v, const std::string& p, T* o) { o->field = r.number(v, p, range); } }
#define HS_INT(T, field, lo) \
  Field<T> { #field, [](const Reader& r, const YAML::Node& v, const std::string& p, T* o) { o->field = r.integer(v, p, lo); } }
#define HS_BOOL(T, field) \
  Field<T> { #field, [](const Reader& r, const YAML::Node& v, const std::string& p, T* o) { o->field = r.boolean(v, p); } }

const Range kPos = Range::positive();
const Range kNonNeg = Range::non_negative();

}  // namespace

void read_workspace(const Reader& r, const YAML::Node& v, const std::string& path, Workspace* out) {
  // wall_thickness ≥ 0.05 m: the rule Scene::validate applies (Box2D needs some thickness).
  static const std::vector<Field<Workspace>> fields = {
      {"lower", [](const Reader& r, const YAML::Node& v, const std::string& p, Workspace* o) { o->lower = r.vec2(v, p); }},
      {"upper", [](const Reader& r, const YAML::Node& v, const std::string& p, Workspace* o) { o->upper = r.vec2(v, p); }},
      HS_BOOL(Workspace, walls),
      HS_NUM(Workspace, wall_thickness, (Range{0.05, std::nullopt, false, false, "a number"})),
  };
  section(r, v, path, fields, out, nullptr);
}

void read_object(const Reader& r, const YAML::Node& v, const std::string& path, ObjectSpec* out) {
  static const std::vector<Field<ObjectSpec>> fields = {
      HS_NUM(ObjectSpec, length, kPos), HS_NUM(ObjectSpec, width, kPos), HS_NUM(ObjectSpec, mass, kPos)};
  section(r, v, path, fields, out, nullptr);
}

static void read_differential(const Reader& r, const YAML::Node& v, const std::string& path, DifferentialDriveSpec* out) {
  using D = DifferentialDriveSpec;
  static const std::vector<Field<D>> fields = {HS_NUM(D, wheel_base, kPos), HS_NUM(D, wheel_radius, kPos),
                                               HS_NUM(D, max_wheel_speed, kPos), HS_NUM(D, max_wheel_acceleration, kPos),
                                               HS_NUM(D, offset, kPos)};
  section(r, v, path, fields, out, nullptr);
}

void read_robot(const Reader& r, const YAML::Node& v, const std::string& path, RobotSpec* out) {
  static const std::vector<Field<RobotSpec>> fields = {
      HS_NUM(RobotSpec, radius, kPos), HS_NUM(RobotSpec, mass, kPos), HS_NUM(RobotSpec, max_speed, kPos),
      HS_NUM(RobotSpec, max_acceleration, kPos),
      // robots.drive: the robot model (issue 16); robots.differential: its parameters.
      {"drive", [](const Reader& r, const YAML::Node& v, const std::string& p, RobotSpec* o) {
         o->drive = r.choice(v, p, {"omni", "differential_offset"});
       }},
      {"differential", [](const Reader& r, const YAML::Node& v, const std::string& p, RobotSpec* o) {
         read_differential(r, v, p, &o->differential);
       }}};
  section(r, v, path, fields, out, nullptr);
}

void read_localization(const Reader& r, const YAML::Node& v, const std::string& path, LocalizationSettings* out) {
  static const std::vector<Field<LocalizationSettings>> fields = {HS_NUM(LocalizationSettings, drift_xy, kNonNeg),
                                                                  HS_NUM(LocalizationSettings, drift_theta, kNonNeg)};
  section(r, v, path, fields, out, nullptr);
}

void read_controller(const Reader& r, const YAML::Node& v, const std::string& path, ControllerSettings* out,
                     std::vector<std::string>* given) {
  using C = ControllerSettings;
  static const std::vector<Field<C>> fields = {
      HS_NUM(C, control_rate, kPos),  HS_NUM(C, replan_rate, kPos),   HS_NUM(C, cruise_speed, kPos),
      HS_NUM(C, kp, kPos),            HS_NUM(C, lookahead, kPos),     HS_NUM(C, goal_tolerance, kPos),
      HS_NUM(C, goal_heading_tolerance, kPos), HS_NUM(C, cull_margin, kNonNeg), HS_NUM(C, point_spacing, kNonNeg),
      HS_BOOL(C, warm_start)};
  section(r, v, path, fields, out, given);
}

void read_simulation(const Reader& r, const YAML::Node& v, const std::string& path, SimulationSettings* out,
                     std::vector<std::string>* given) {
  using S = SimulationSettings;
  static const std::vector<Field<S>> fields = {
      HS_NUM(S, physics_rate, kPos),        HS_INT(S, velocity_iterations, 1), HS_INT(S, position_iterations, 1),
      HS_NUM(S, timeout, kPos),             HS_NUM(S, max_formation_error, kPos), HS_NUM(S, max_joint_force, kPos),
      HS_BOOL(S, stop_on_collision)};
  section(r, v, path, fields, out, given);
}

void read_laser(const Reader& r, const YAML::Node& v, const std::string& path, LaserSettings* out,
                std::vector<std::string>* given) {
  using L = LaserSettings;
  static const std::vector<Field<L>> fields = {
      HS_INT(L, beams, 1),
      {"angle_min", [](const Reader& r, const YAML::Node& v, const std::string& p, L* o) { o->angle_min = r.angle(v, p); }},
      {"angle_increment",
       [](const Reader& r, const YAML::Node& v, const std::string& p, L* o) {
         const double x = r.angle(v, p);
         if (!(x > 0.0)) r.fail(p, "a positive angle", v);
         o->angle_increment = x;
       }},
      HS_NUM(L, range_min, kNonNeg),
      HS_NUM(L, range_max, kPos),
      HS_NUM(L, noise_std, kNonNeg),
      HS_NUM(L, dropout_probability, (Range{0.0, 1.0, false, true, "a number"})),
  };
  section(r, v, path, fields, out, given);
}

void read_potential(const Reader& r, const YAML::Node& v, const std::string& path, PotentialParams* out) {
  using P = PotentialParams;
  static const std::vector<Field<P>> fields = {
      HS_NUM(P, n, (Range{1.0, std::nullopt, false, false, "a number"})),
      HS_NUM(P, B, kNonNeg),
      HS_NUM(P, d_max, kPos),
      HS_NUM(P, d_min, kPos),
      {"normalization",
       [](const Reader& r, const YAML::Node& v, const std::string& p, P* o) {
         const std::string s = r.choice(v, p, {"active", "all_points", "sum"});
         o->normalization = s == "active" ? Normalization::active
                            : s == "all_points" ? Normalization::all_points : Normalization::sum;
       }},
  };
  section(r, v, path, fields, out, nullptr);
}

void read_optimizer(const Reader& r, const YAML::Node& v, const std::string& path, OptimizerSettings* out,
                    std::vector<std::string>* given) {
  using O = OptimizerSettings;
  static const std::vector<Field<O>> fields = {
      HS_NUM(O, k, kPos),
      HS_INT(O, iterations, 1),
      {"order",
       [](const Reader& r, const YAML::Node& v, const std::string& p, O* o) {
         o->order = r.choice(v, p, {"sweep_major", "point_major"}) == "sweep_major" ? IterationOrder::sweep_major
                                                                                     : IterationOrder::point_major;
       }},
      HS_NUM(O, levenberg, kPos),
      HS_NUM(O, max_step, kPos),
      HS_NUM(O, max_dtheta, kPos),
      HS_NUM(O, tolerance, kNonNeg),
  };
  section(r, v, path, fields, out, given);
}

void read_baseline(const Reader& r, const YAML::Node& v, const std::string& path, OptimizerSettings* out) {
  using O = OptimizerSettings;
  static const std::vector<Field<O>> fields = {
      {"radius", [](const Reader& r, const YAML::Node& v, const std::string& p, O* o) { o->baseline_radius = r.number(v, p, kPos); }},
      {"k", [](const Reader& r, const YAML::Node& v, const std::string& p, O* o) { o->baseline_k = r.number(v, p, kNonNeg); }},
  };
  section(r, v, path, fields, out, nullptr);
}

#undef HS_NUM
#undef HS_INT
#undef HS_BOOL

}  // namespace hyperspring::io::detail
