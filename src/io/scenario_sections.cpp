// The flat settings sections of a scenario file, read from the structs' field declarations
// (io/field_reader.hpp; sim/scene_fields.hpp, method/method_fields.hpp). Each key's check is
// the file format's only: its type. The defaults are the structs' own, and every value rule
// is the C++ validation's, which the top level runs on the filled structs.
#include "io/field_reader.hpp"
#include "io/scenario_parts.hpp"
#include "method/method_fields.hpp"
#include "sim/scene_fields.hpp"

namespace hyperspring::io::detail {

void read_workspace(const Reader& r, const YAML::Node& v, const std::string& path, Workspace* out) {
  read_section(r, v, path, out);
}
void read_object(const Reader& r, const YAML::Node& v, const std::string& path, ObjectSpec* out) {
  read_section(r, v, path, out);
}
void read_robot(const Reader& r, const YAML::Node& v, const std::string& path, RobotSpec* out) {
  read_section(r, v, path, out);
}
void read_localization(const Reader& r, const YAML::Node& v, const std::string& path, LocalizationSettings* out) {
  read_section(r, v, path, out);
}
void read_controller(const Reader& r, const YAML::Node& v, const std::string& path, ControllerSettings* out,
                     std::vector<std::string>* given) {
  read_section(r, v, path, out, given);
}
void read_simulation(const Reader& r, const YAML::Node& v, const std::string& path, SimulationSettings* out,
                     std::vector<std::string>* given) {
  read_section(r, v, path, out, given);
}
void read_laser(const Reader& r, const YAML::Node& v, const std::string& path, LaserSettings* out,
                std::vector<std::string>* given) {
  read_section(r, v, path, out, given);
}

void read_potential(const Reader& r, const YAML::Node& v, const std::string& path, PotentialParams* out) {
  read_section(r, v, path, out);
}
void read_optimizer(const Reader& r, const YAML::Node& v, const std::string& path, OptimizerSettings* out,
                    std::vector<std::string>* given) {
  read_section(r, v, path, out, given);
}

// `method.baseline`: the baseline_* fields under their short names.
void read_baseline(const Reader& r, const YAML::Node& v, const std::string& path, OptimizerSettings* out) {
  const YAML::Node d = r.mapping(v, path, {"radius", "k"});
  const YAML::Node& cd = d;
  if (cd["radius"]) out->baseline_radius = r.number(cd["radius"], join(path, "radius"));
  if (cd["k"]) out->baseline_k = r.number(cd["k"], join(path, "k"));
}

}  // namespace hyperspring::io::detail
