// hyperspring._core: one bind_<area>() per area, each in its own file.
#include "common.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "hyperspring C++ core: hyperelliptic potential, spring path optimiser, simulator, planner";
  m.attr("__version__") = HYPERSPRING_VERSION;
  m.def(
      "_view_address",
      [](hyperspring::bindings::ArrayLike points) {
        auto a = hyperspring::bindings::to_points(points, "points");
        return reinterpret_cast<std::uintptr_t>(hyperspring::bindings::points_view(a).data());
      },
      pybind11::arg("points"),
      "Address of the data the core sees for `points` (testing aid: equals the array's own address when no copy is made).");
  hyperspring::bindings::bind_potential(m);
  hyperspring::bindings::bind_geometry(m);
  hyperspring::bindings::bind_adaptive(m);
  hyperspring::bindings::bind_optimizer(m);
  hyperspring::bindings::bind_planner(m);    // before bind_simulator: ObstacleSet.grids names OccupancyGrid
  hyperspring::bindings::bind_simulator(m);
  hyperspring::bindings::bind_batch(m);
  hyperspring::bindings::bind_scene_model(m);
  hyperspring::bindings::bind_io(m);
  hyperspring::bindings::bind_se2(m);
  hyperspring::bindings::bind_faults(m);
  hyperspring::bindings::bind_movers(m);
  hyperspring::bindings::bind_fields(m);
  hyperspring::bindings::bind_registry(m);
}
