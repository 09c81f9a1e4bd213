// Movers: MoverKind, MoverSpec, SeparationSettings, MoverTrackingSettings, Scene.movers /
// Scene.separation / Scene.mover_tracking (the motion
// models are listed by registered("motion_model"), bind_registry.cpp). What a run reports
// about them is declared in sim/result_fields.hpp.
#include "common.hpp"
#include "declared.hpp"
#include "hyperspring/sim/movers.hpp"
#include "hyperspring/sim/simulator.hpp"
#include "sim/mover_fields.hpp"

namespace hyperspring::bindings {

void bind_movers(py::module_& m) {
  bind_enum<MoverKind>(m);
  bind_declared<MoverSpec>(m, "One moving obstacle (a scenario file's obstacles.movers entry; docs/movers.md).");
  bind_declared<SeparationSettings>(m, "Speed and separation monitoring around the formation (docs/movers.md).");
  bind_declared<MoverTrackingSettings>(m, "Tracking and prediction of the movers from the scans (docs/movers.md).");
  auto scene = py::reinterpret_borrow<py::class_<Scene>>(m.attr("Scene"));
  scene.HS_RW(Scene, movers, "list of MoverSpec, in the truth only (a copy: assign a new list to change it)")
      .HS_RW(Scene, separation, "SeparationSettings")
      .HS_RW(Scene, mover_tracking, "MoverTrackingSettings");
}

}  // namespace hyperspring::bindings
