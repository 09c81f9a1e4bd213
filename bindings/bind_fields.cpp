// fields(cls): the declared fields of a settings or result class, for parameter declarations
// (ROS nodes), saving results and the generated docs tables.
#include "declared.hpp"

namespace hyperspring::bindings {

std::vector<std::pair<PyObject*, std::function<py::list()>>>& declared_listings() {
  static std::vector<std::pair<PyObject*, std::function<py::list()>>> listings;
  return listings;
}

void bind_fields(py::module_& m) {
  m.def(
      "fields",
      [](const py::type& cls) {
        for (const auto& [type, listing] : declared_listings())
          if (type == cls.ptr()) return listing();
        throw py::type_error(py::str(cls.attr("__name__")).cast<std::string>() + " declares no fields");
      },
      py::arg("cls"),
      "The declared fields of a settings or result class, in order: dicts with name, type, unit, range "
      "(text; lo and hi as numbers), rule (one naming other fields), default, doc, key (where a scenario "
      "file gives it, when not under its own name in its section) and, for choices, choices.");
  m.def(
      "declared_classes",
      [] {
        py::list out;
        for (const auto& entry : declared_listings()) out.append(py::handle(entry.first));
        return out;
      },
      "Every class that declares its fields (see fields()), in binding order.");
}

}  // namespace hyperspring::bindings
