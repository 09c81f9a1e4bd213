// The scenario file's `obstacles.movers:` list and `separation:` and `mover_tracking:` sections (movers.hpp,
// docs/movers.md). Keys and types are checked here, from the fields' declarations; the
// ranges and the motion model's name are Scene::validate's (mover_validation.cpp), with the
// same key paths.
#include <string>
#include <vector>

#include "io/field_reader.hpp"
#include "io/scenario_parts.hpp"
#include "sim/mover_fields.hpp"

namespace hyperspring::io::detail {

void read_movers(const Reader& r, const YAML::Node& v, std::vector<MoverSpec>* out) {
  const YAML::Node list = r.list(v, "obstacles.movers", "a list of movers ({kind: person, model: waypoints, ...})");
  if (list.size() > 200)
    r.fail_message("obstacles.movers", "at most 200 movers, got " + std::to_string(list.size()));
  const YAML::Node& cl = list;
  for (std::size_t i = 0; i < cl.size(); ++i) {
    MoverSpec m;
    read_section(r, cl[i], join("obstacles.movers", i), &m);
    out->push_back(m);
  }
}

void read_separation(const Reader& r, const YAML::Node& v, SeparationSettings* out) {
  read_section(r, v, "separation", out);
}

void read_mover_tracking(const Reader& r, const YAML::Node& v, MoverTrackingSettings* out) {
  read_section(r, v, "mover_tracking", out);
}

}  // namespace hyperspring::io::detail
