// The extension points' tables as Python sees them: `registered(kind)` lists each entry's name,
// doc and what it declares, in registration order, so that no Python list repeats a C++ table.
#include <string>

#include "common.hpp"
#include "hyperspring/io/scenario.hpp"
#include "method/model_registry.hpp"
#include "planning/se2_fields.hpp"
#include "sim/localizer_registry.hpp"
#include "sim/mover_models.hpp"
#include "sim/robot_model.hpp"
#include "sim/scene_fields.hpp"

namespace hyperspring::bindings {

namespace {

py::dict entry(const std::string& name, const std::string& doc) {
  py::dict d;
  d["name"] = name;
  d["doc"] = doc;
  return d;
}

py::list obstacle_models() {
  py::list out;
  for (const detail::ModelEntry& e : detail::model_registry().entries()) {
    py::dict d = entry(e.name, e.doc);
    d["builtin"] = e.id.has_value();
    d["parameters"] = py::cast(e.parameters);
    out.append(d);
  }
  return out;
}

py::list methods() {
  py::list out;
  for (const io::MethodInfo& m : io::method_table()) {
    py::dict d = entry(m.name, detail::find_model(m.model).doc);
    d["model"] = m.model;
    d["sections"] = py::cast(m.sections);
    d["replans"] = m.replans;
    out.append(d);
  }
  return out;
}

py::list registered(const std::string& kind) {
  py::list out;
  if (kind == "obstacle_model") return obstacle_models();
  if (kind == "method") return methods();
  if (kind == "robot_model") {
    for (const detail::RobotModelEntry& e : detail::robot_model_registry().entries()) out.append(entry(e.name, e.doc));
  } else if (kind == "motion_model") {
    for (const detail::MotionModelEntry& e : detail::motion_model_registry().entries()) out.append(entry(e.name, e.doc));
  } else if (kind == "localizer") {
    for (const detail::LocalizerInfo& e : detail::localizer_infos().entries()) out.append(entry(e.name, e.doc));
  } else if (kind == "se2_planner") {
    for (const std::string& name : detail::se2_planner_names()) out.append(entry(name, ""));
  } else {
    throw py::value_error("registered: kind must be one of obstacle_model, method, robot_model, motion_model, "
                          "localizer, se2_planner, got '" + kind + "'");
  }
  return out;
}

}  // namespace

void bind_registry(py::module_& m) {
  m.def("registered", &registered, py::arg("kind"),
        R"doc(The registered entries of one C++ extension point, in registration order.

kind : {"obstacle_model", "method", "robot_model", "motion_model", "localizer", "se2_planner"}

Each entry is a dict with name and doc. Obstacle models add builtin (False for a plug-in)
and parameters (the model_parameters keys it reads); methods (as scenario files and the CLI
name them) add model (their obstacle model), sections (the `method:` coefficient sections a
profile for them may give) and replans (True for a method that replans in closed loop).
Raises ValueError for another kind.)doc");
}

}  // namespace hyperspring::bindings
