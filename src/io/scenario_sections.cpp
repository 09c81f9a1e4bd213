// The flat settings sections of a scenario file. Each key's check is the file
// format's only: its type (number, integer, bool, choice, angle, point). The
// defaults are the structs' own, and every value rule (ranges and cross-field
// rules) is the C++ validation's (Scene::validate and the settings' validate
// functions), which the top level runs on the filled structs.
#include <functional>

#include "io/scenario_parts.hpp"
#include "sim/localizer_registry.hpp"
#include "sim/robot_model.hpp"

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

#define HS_NUM(T, field) \
  Field<T> { #field, [](const Reader& r, const YAML::Node& v, const std::string& p, T* o) { o->field = r.number(v, p); } }
#define HS_INT(T, field) \
  Field<T> { #field, [](const Reader& r, const YAML::Node& v, const std::string& p, T* o) { o->field = r.integer(v, p); } }
#define HS_BOOL(T, field) \
  Field<T> { #field, [](const Reader& r, const YAML::Node& v, const std::string& p, T* o) { o->field = r.boolean(v, p); } }

}  // namespace

void read_workspace(const Reader& r, const YAML::Node& v, const std::string& path, Workspace* out) {
  static const std::vector<Field<Workspace>> fields = {
      {"lower", [](const Reader& r, const YAML::Node& v, const std::string& p, Workspace* o) { o->lower = r.vec2(v, p); }},
      {"upper", [](const Reader& r, const YAML::Node& v, const std::string& p, Workspace* o) { o->upper = r.vec2(v, p); }},
      HS_BOOL(Workspace, walls),
      HS_NUM(Workspace, wall_thickness),
  };
  section(r, v, path, fields, out, nullptr);
}

void read_object(const Reader& r, const YAML::Node& v, const std::string& path, ObjectSpec* out) {
  static const std::vector<Field<ObjectSpec>> fields = {
      HS_NUM(ObjectSpec, length), HS_NUM(ObjectSpec, width), HS_NUM(ObjectSpec, mass)};
  section(r, v, path, fields, out, nullptr);
}

static void read_differential(const Reader& r, const YAML::Node& v, const std::string& path, DifferentialDriveSpec* out) {
  using D = DifferentialDriveSpec;
  static const std::vector<Field<D>> fields = {HS_NUM(D, wheel_base), HS_NUM(D, wheel_radius),
                                               HS_NUM(D, max_wheel_speed), HS_NUM(D, max_wheel_acceleration),
                                               HS_NUM(D, offset)};  // ranges: validate_differential_offset_robot
  section(r, v, path, fields, out, nullptr);
}

void read_robot(const Reader& r, const YAML::Node& v, const std::string& path, RobotSpec* out) {
  static const std::vector<Field<RobotSpec>> fields = {
      HS_NUM(RobotSpec, radius), HS_NUM(RobotSpec, mass), HS_NUM(RobotSpec, max_speed),
      HS_NUM(RobotSpec, max_acceleration),
      // robots.drive: a registered robot model (sim/robot_model.hpp); robots.differential: its parameters.
      {"drive", [](const Reader& r, const YAML::Node& v, const std::string& p, RobotSpec* o) {
         o->drive = r.choice(v, p, hyperspring::detail::robot_model_names());
       }},
      {"differential", [](const Reader& r, const YAML::Node& v, const std::string& p, RobotSpec* o) {
         read_differential(r, v, p, &o->differential);
       }}};
  section(r, v, path, fields, out, nullptr);
}

void read_localization(const Reader& r, const YAML::Node& v, const std::string& path, LocalizationSettings* out) {
  using L = LocalizationSettings;
  static const std::vector<Field<L>> fields = {
      HS_NUM(L, drift_xy), HS_NUM(L, drift_theta),
      // issue 17: map correction (ranges: Scene::validate)
      {"model",
       [](const Reader& r, const YAML::Node& v, const std::string& p, L* o) {
         o->model = r.choice(v, p, hyperspring::detail::localizer_registry().names());
       }},
      HS_NUM(L, correction_rate), HS_INT(L, correction_beam_stride), HS_INT(L, correction_min_points),
      HS_NUM(L, correction_max_distance), HS_NUM(L, correction_min_inlier_fraction)};
  section(r, v, path, fields, out, nullptr);
}

// Deliberately parallel to read_simulation and read_laser below: one field table per section,
// one entry per key (the file format spelled out, not repeated logic).
void read_controller(const Reader& r, const YAML::Node& v, const std::string& path, ControllerSettings* out,
                     std::vector<std::string>* given) {
  using C = ControllerSettings;
  static const std::vector<Field<C>> fields = {
      HS_NUM(C, control_rate),  HS_NUM(C, replan_rate),   HS_NUM(C, cruise_speed),
      HS_NUM(C, kp),            HS_NUM(C, lookahead),     HS_NUM(C, goal_tolerance),
      HS_NUM(C, goal_heading_tolerance), HS_NUM(C, cull_margin), HS_NUM(C, point_spacing),
      HS_BOOL(C, warm_start),
      // issue 17: formation control (ranges: Scene::validate)
      {"formation",
       [](const Reader& r, const YAML::Node& v, const std::string& p, C* o) {
         const std::string f = r.choice(v, p, {"automatic", "independent", "relative"});
         o->formation = f == "automatic" ? FormationControl::automatic
                        : f == "relative" ? FormationControl::relative : FormationControl::independent;
       }},
      HS_NUM(C, relative_heading_noise), HS_NUM(C, compliance)};
  section(r, v, path, fields, out, given);
}

void read_simulation(const Reader& r, const YAML::Node& v, const std::string& path, SimulationSettings* out,
                     std::vector<std::string>* given) {
  using S = SimulationSettings;
  static const std::vector<Field<S>> fields = {
      HS_NUM(S, physics_rate),        HS_INT(S, velocity_iterations), HS_INT(S, position_iterations),
      HS_NUM(S, timeout),             HS_NUM(S, max_formation_error), HS_NUM(S, max_joint_force),
      HS_BOOL(S, stop_on_collision)};
  section(r, v, path, fields, out, given);
}

void read_laser(const Reader& r, const YAML::Node& v, const std::string& path, LaserSettings* out,
                std::vector<std::string>* given) {
  using L = LaserSettings;
  static const std::vector<Field<L>> fields = {
      HS_INT(L, beams),
      {"angle_min", [](const Reader& r, const YAML::Node& v, const std::string& p, L* o) { o->angle_min = r.angle(v, p); }},
      {"angle_increment",
       [](const Reader& r, const YAML::Node& v, const std::string& p, L* o) { o->angle_increment = r.angle(v, p); }},
      HS_NUM(L, range_min),
      HS_NUM(L, range_max),
      HS_NUM(L, noise_std),
      HS_NUM(L, dropout_probability),
  };
  section(r, v, path, fields, out, given);
}

void read_potential(const Reader& r, const YAML::Node& v, const std::string& path, PotentialParams* out) {
  using P = PotentialParams;
  static const std::vector<Field<P>> fields = {
      HS_NUM(P, n),
      HS_NUM(P, B),
      HS_NUM(P, d_max),
      HS_NUM(P, d_min),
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
      HS_NUM(O, k),
      HS_INT(O, iterations),
      {"order",
       [](const Reader& r, const YAML::Node& v, const std::string& p, O* o) {
         o->order = r.choice(v, p, {"sweep_major", "point_major"}) == "sweep_major" ? IterationOrder::sweep_major
                                                                                     : IterationOrder::point_major;
       }},
      HS_NUM(O, levenberg),
      HS_NUM(O, max_step),
      HS_NUM(O, max_dtheta),
      HS_NUM(O, tolerance),
  };
  section(r, v, path, fields, out, given);
}

void read_baseline(const Reader& r, const YAML::Node& v, const std::string& path, OptimizerSettings* out) {
  using O = OptimizerSettings;
  static const std::vector<Field<O>> fields = {
      {"radius", [](const Reader& r, const YAML::Node& v, const std::string& p, O* o) { o->baseline_radius = r.number(v, p); }},
      {"k", [](const Reader& r, const YAML::Node& v, const std::string& p, O* o) { o->baseline_k = r.number(v, p); }},
  };
  section(r, v, path, fields, out, nullptr);
}

#undef HS_NUM
#undef HS_INT
#undef HS_BOOL

}  // namespace hyperspring::io::detail
