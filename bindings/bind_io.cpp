// Bindings for hyperspring::io: the one scenario loader (ScenarioFile, with
// ScenarioError a ValueError) and the ROS map reader (read_pgm, load_ros_map,
// map_image_to_grid for images Python decodes itself, e.g. PNG).
#include "common.hpp"
#include "hyperspring/io/map_io.hpp"
#include "hyperspring/io/scenario.hpp"

namespace hyperspring::bindings {

namespace {

py::dict expected_dict(const io::Expected& e) {
  py::dict d;
  auto opt = [](const std::optional<bool>& b) { return b ? py::object(py::bool_(*b)) : py::object(py::none()); };
  d["collided"] = opt(e.collided);
  d["reached_goal"] = opt(e.reached_goal);
  d["optimize_collision_free"] = opt(e.optimize_collision_free);
  d["note"] = e.note;
  return d;
}

py::list map_sources(const std::vector<io::MapSource>& maps) {
  py::list out;
  for (const io::MapSource& s : maps) out.append(py::make_tuple(s.file, s.offset));
  return out;
}

// {section: {key: value}} of the quick overrides the file gave, values read from the structs.
py::dict quick_dict(const io::QuickOverrides& q) {
  py::dict out;
  for (const auto& [section, keys] : q.keys) {
    py::object obj = section == "laser"        ? py::cast(q.laser)
                     : section == "optimizer"  ? py::cast(q.optimizer)
                     : section == "controller" ? py::cast(q.controller)
                                               : py::cast(q.simulation);
    py::dict values;
    for (const std::string& k : keys) values[py::str(k)] = obj.attr(k.c_str());
    out[py::str(section)] = values;
  }
  return out;
}

void bind_scenario(py::module_& m) {
  py::class_<io::Scenario>(m, "ScenarioFile", R"doc(A scenario file as the C++ loader reads it (docs/scenarios.md).

`scene` holds every setting (defaults from the C++ structs); build_scene(method, quick)
returns the complete, validated Scene. hyperspring.scenario.Scenario wraps this.)doc")
      .def_readonly("name", &io::Scenario::name)
      .def_readonly("description", &io::Scenario::description)
      .def_readonly("source", &io::Scenario::source, "file name used in messages")
      .def_readonly("base_dir", &io::Scenario::base_dir, "folder relative paths are resolved against")
      .def_readonly("scene", &io::Scenario::scene, "the Scene as read (file waypoints; default method's model)")
      .def_readonly("method", &io::Scenario::method, "method.default")
      .def_readonly("profile_file", &io::Scenario::profile_file, "method.profile's file ('' if none)")
      .def_readonly("path_spacing", &io::Scenario::path_spacing, "path.spacing [m] between pathway points (0: path.points)")
      .def_property_readonly("planner",
                             [](const io::Scenario& s) -> py::object {
                               if (!s.planner) return py::none();
                               const PlannerSettings& p = s.planner->settings;
                               py::dict d;
                               d["type"] = "astar";
                               d["clearance"] = p.clearance;
                               d["resolution"] = s.planner->resolution;
                               d["diagonal"] = p.diagonal;
                               d["shortcut"] = p.shortcut;
                               d["unknown_is_occupied"] = p.unknown_is_occupied;
                               return std::move(d);
                             })
      .def_property_readonly("obstacle_maps", [](const io::Scenario& s) { return map_sources(s.obstacle_maps); },
                             "[(file, offset)] of scene.obstacles.grids")
      .def_property_readonly("prior_maps", [](const io::Scenario& s) { return map_sources(s.prior_maps); },
                             "[(file, offset)] of scene.prior_map.grids")
      .def_property_readonly("expected",
                             [](const io::Scenario& s) {
                               py::dict d;
                               for (const auto& [k, e] : s.expected) d[py::str(k)] = expected_dict(e);
                               return d;
                             })
      .def_property_readonly("quick", [](const io::Scenario& s) { return quick_dict(s.quick); })
      .def("quick_scene_settings",
           [](const io::Scenario& s) {
             return py::make_tuple(s.quick.laser, s.quick.optimizer, s.quick.controller, s.quick.simulation);
           },
           "(laser, optimizer, controller, simulation) with the quick overrides applied")
      .def_property_readonly("realistic",
                             [](const io::Scenario& s) {
                               py::dict out;
                               for (const auto& [section, keys] : s.realistic.keys) {
                                 py::object obj = section == "laser" ? py::cast(s.realistic.laser)
                                                                     : py::cast(s.realistic.localization);
                                 py::dict values;
                                 for (const std::string& k : keys) values[py::str(k)] = obj.attr(k.c_str());
                                 out[py::str(section)] = values;
                               }
                               return out;
                             })
      .def("realistic_scene_settings",
           [](const io::Scenario& s, bool quick) {
             return py::make_tuple(quick ? s.realistic.quick_laser : s.realistic.laser, s.realistic.localization);
           },
           py::arg("quick") = false, "(laser, localization) with the realistic overrides applied")
      .def("planner_grid", &io::Scenario::planner_grid, "rasterize(prior map, workspace, planner resolution)")
      .def("waypoints", &io::Scenario::waypoints, "the file's waypoints, or the A* path on the prior map")
      .def(
          "build_scene",
          [](const io::Scenario& s, const std::string& method, bool quick, OptionalArrayLike waypoints, bool realistic) {
            if (waypoints.is_none()) return s.build_scene(method, quick, s.waypoints(), realistic);
            return s.build_scene(method, quick, to_rows(waypoints, "waypoints"), realistic);
          },
          py::arg("method"), py::arg("quick") = false, py::arg("waypoints") = py::none(), py::arg("realistic") = false,
          "The complete, validated Scene for `method` (waypoints: given, or waypoints()).");
  m.def("load_scenario_file", &io::load_scenario, py::arg("path"), "Reads and validates a scenario file.");
  m.def("parse_scenario_text", &io::parse_scenario, py::arg("text"), py::arg("source") = "<string>",
        py::arg("base_dir") = ".", "parse_scenario: the same from YAML text.");
}

}  // namespace

void bind_maps(py::module_& m);  // bind_maps.cpp

void bind_io(py::module_& m) {
  py::register_exception<io::ScenarioError>(m, "ScenarioError", PyExc_ValueError);
  py::register_exception<io::MapFileNotFound>(m, "MapFileNotFoundError", PyExc_FileNotFoundError);
  bind_scenario(m);
  bind_maps(m);
  bind_profile(m);
}

}  // namespace hyperspring::bindings
