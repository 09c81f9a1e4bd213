// Fault injection: FaultKind, FaultSpec, SafetyMode, SafetySettings, Scene.faults /
// Scene.safety (what a run reports, SafetyRecord, is declared in sim/result_fields.hpp).
#include "common.hpp"
#include "declared.hpp"
#include "sim/fault_fields.hpp"
#include "hyperspring/sim/faults.hpp"
#include "hyperspring/sim/simulator.hpp"

namespace hyperspring::bindings {

void bind_faults(py::module_& m) {
  bind_enum<FaultKind>(m);
  bind_declared<FaultSpec>(m, "One scheduled fault (a scenario file's faults: entry).");
  bind_enum<SafetyMode>(m);
  bind_declared<SafetySettings>(m, "The safety monitor (docs/reliability.md).");
  auto scene = py::reinterpret_borrow<py::class_<Scene>>(m.attr("Scene"));
  scene.HS_RW(Scene, faults, "list of FaultSpec (a copy: assign a new list to change it)")
      .HS_RW(Scene, safety, "SafetySettings");
}

}  // namespace hyperspring::bindings
