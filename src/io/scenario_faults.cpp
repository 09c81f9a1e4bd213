// The scenario file's `faults:` list and `safety:` section (faults.hpp,
// docs/reliability.md "Fault injection"). Types and allowed keys are checked here;
// the ranges are Scene::validate's (fault_validation.cpp), with the same key paths.
#include <limits>
#include <string>
#include <vector>

#include "io/field_reader.hpp"
#include "io/scenario_parts.hpp"
#include "sim/fault_fields.hpp"

namespace hyperspring::io::detail {

namespace {

std::vector<std::string> allowed_keys(FaultKind kind) {
  std::vector<std::string> keys = {"kind", "start"};
  switch (kind) {
    case FaultKind::laser_blackout:
    case FaultKind::wheel_stall: keys.insert(keys.end(), {"duration", "robot"}); break;
    case FaultKind::laser_dropout:
    case FaultKind::wheel_slowdown: keys.insert(keys.end(), {"duration", "robot", "fraction"}); break;
    case FaultKind::localization_jump: keys.insert(keys.end(), {"robot", "offset"}); break;
    case FaultKind::obstacle_appears: keys.insert(keys.end(), {"distance", "radius"}); break;
  }
  return keys;
}

int read_robot_index(const Reader& r, const YAML::Node& v, const std::string& path) {
  if (!v) return -1;
  if (kind_of(v) == ScalarKind::string && v.IsScalar() && v.Scalar() == "both") return -1;
  if (kind_of(v) == ScalarKind::integer && (v.Scalar() == "1" || v.Scalar() == "2")) return v.Scalar() == "1" ? 0 : 1;
  r.fail(path, "1, 2 or both", v);
}

FaultSpec read_fault(const Reader& r, const YAML::Node& v, const std::string& path) {
  if (!v.IsDefined() || !v.IsMap()) r.fail(path, "a mapping with keys kind, start, ...", v);
  const YAML::Node& cv = v;
  FaultSpec f;
  fields::enum_from_name(r.choice(cv["kind"], join(path, "kind"), fields::enum_names<FaultKind>()), &f.kind);
  const YAML::Node d = r.mapping(v, path, allowed_keys(f.kind), {"kind", "start"});
  const YAML::Node& cd = d;
  f.start = r.number(cd["start"], join(path, "start"), Range::non_negative());
  if (cd["duration"]) f.duration = r.number(cd["duration"], join(path, "duration"), Range::positive());
  f.robot = read_robot_index(r, cd["robot"], join(path, "robot"));
  if (cd["fraction"]) f.fraction = r.number(cd["fraction"], join(path, "fraction"));
  else if (f.kind == FaultKind::wheel_slowdown) f.fraction = 0.5;
  if (f.kind == FaultKind::localization_jump) {
    if (!cd["offset"]) r.fail_message(join(path, "offset"), "missing required key");
    f.offset = r.pose(cd["offset"], join(path, "offset"));
  }
  if (cd["distance"]) f.distance = r.number(cd["distance"], join(path, "distance"), Range::positive());
  if (cd["radius"]) f.radius = r.number(cd["radius"], join(path, "radius"), Range::positive());
  return f;
}

}  // namespace

void read_faults(const Reader& r, const YAML::Node& v, std::vector<FaultSpec>* out) {
  const YAML::Node list = r.list(v, "faults", "a list of faults ({kind: ..., start: ...})");
  if (list.size() > 100) r.fail_message("faults", "at most 100 faults, got " + std::to_string(list.size()));
  const YAML::Node& cl = list;
  for (std::size_t i = 0; i < cl.size(); ++i) out->push_back(read_fault(r, cl[i], join("faults", i)));
}

void read_safety(const Reader& r, const YAML::Node& v, SafetySettings* out) {
  read_section(r, v, "safety", out);
}

}  // namespace hyperspring::io::detail
