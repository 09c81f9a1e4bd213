// The extension points' registries as Python sees them: `registered(kind)` lists each
// entry's name, doc and declared parameters, so that no Python list repeats a C++ table.
#include <string>

#include "common.hpp"
#include "method/model_registry.hpp"
#include "sim/localizer_registry.hpp"
#include "sim/robot_model.hpp"

namespace hyperspring::bindings {

namespace {

py::list parameters(const std::vector<detail::ParameterSpec>& specs) {
  py::list out;
  for (const detail::ParameterSpec& p : specs) {
    py::dict d;
    d["name"] = p.name;
    d["default"] = p.default_value;
    d["min"] = p.min;
    d["max"] = p.max;
    d["unit"] = p.unit;
    d["doc"] = p.doc;
    out.append(d);
  }
  return out;
}

template <class Entry>
py::dict common(const Entry& e) {
  py::dict d;
  d["name"] = e.name;
  d["doc"] = e.doc;
  d["parameters"] = parameters(e.parameters);
  return d;
}

py::list registered(const std::string& kind) {
  py::list out;
  if (kind == "obstacle_model") {
    for (const detail::ModelEntry& e : detail::model_registry().entries()) {
      py::dict d = common(e);
      d["method"] = e.method;
      d["sections"] = e.sections;
      d["builtin"] = e.id.has_value();
      out.append(d);
    }
  } else if (kind == "robot_model") {
    for (const detail::RobotModelEntry& e : detail::robot_model_registry().entries()) out.append(common(e));
  } else if (kind == "localizer") {
    for (const detail::LocalizerEntry& e : detail::localizer_registry().entries()) {
      py::dict d = common(e);
      d["builtin"] = e.id.has_value();
      out.append(d);
    }
  } else {
    throw py::value_error("registered: kind must be one of obstacle_model, robot_model, localizer, got '" + kind + "'");
  }
  return out;
}

}  // namespace

void bind_registry(py::module_& m) {
  m.def("registered", &registered, py::arg("kind"),
        R"doc(The registered entries of one C++ extension point, in registration order.

kind : {"obstacle_model", "robot_model", "localizer"}

Each entry is a dict: name, doc, parameters (a list of dicts: name, default, min, max,
unit, doc); obstacle models add method (the scenario-file name, e.g. "baseline"),
sections (the typed coefficient sections of a scenario's method:) and builtin; localisers
add builtin. Raises ValueError for another kind.)doc");
}

}  // namespace hyperspring::bindings
