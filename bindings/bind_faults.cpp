// Fault injection: FaultKind, FaultSpec, SafetyMode, SafetySettings, Scene.faults /
// Scene.safety, and what a run reports (SimulationResult.aborted, .safety_log of SafetyRecord).
#include "common.hpp"
#include "hyperspring/sim/faults.hpp"
#include "hyperspring/sim/simulator.hpp"

namespace hyperspring::bindings {

void bind_faults(py::module_& m) {
  py::enum_<FaultKind>(m, "FaultKind", "A fault the closed loop can inject (docs/reliability.md).")
      .value("laser_blackout", FaultKind::laser_blackout, "no scan during the interval")
      .value("laser_dropout", FaultKind::laser_dropout, "`fraction` of the beams return nothing")
      .value("wheel_stall", FaultKind::wheel_stall, "the drive does not move")
      .value("wheel_slowdown", FaultKind::wheel_slowdown, "the drive reaches `fraction` of the command")
      .value("localization_jump", FaultKind::localization_jump, "believed pose jumps by `offset`")
      .value("obstacle_appears", FaultKind::obstacle_appears, "a circle appears ahead of the object");
  py::class_<FaultSpec>(m, "FaultSpec", "One scheduled fault (a scenario file's faults: entry).")
      .def(py::init<>())
      .HS_RW(FaultSpec, kind, "FaultKind")
      .HS_RW(FaultSpec, start, "[s], >= 0")
      .HS_RW(FaultSpec, duration, "[s], > 0 (inf: to the end); interval faults")
      .HS_RW(FaultSpec, robot, "0, 1, or -1 for both")
      .HS_RW(FaultSpec, fraction, "dropout: beams lost, (0, 1]; slowdown: speed factor, [0, 1)")
      .HS_POSE(FaultSpec, offset, "(3,) localization_jump (dx, dy, dtheta) [m, m, rad]")
      .HS_RW(FaultSpec, distance, "obstacle_appears: gap ahead of the object's front [m]")
      .HS_RW(FaultSpec, radius, "obstacle_appears: circle radius [m]");
  py::enum_<SafetyMode>(m, "SafetyMode", "When the safety monitor runs.")
      .value("automatic", SafetyMode::automatic, "when the scene lists faults")
      .value("on", SafetyMode::on)
      .value("off", SafetyMode::off);
  py::class_<SafetySettings>(m, "SafetySettings", "The safety monitor (docs/reliability.md).")
      .def(py::init<>())
      .HS_RW(SafetySettings, mode, "SafetyMode")
      .HS_RW(SafetySettings, margin, "[m] added to the stopping distance")
      .HS_RW(SafetySettings, reaction_time, "[s]")
      .HS_RW(SafetySettings, blind_time, "no scan for longer: hold [s]")
      .HS_RW(SafetySettings, jump_threshold, "believed move per period that aborts [m]")
      .HS_RW(SafetySettings, resume_after, "[s]")
      .HS_RW(SafetySettings, abort_after, "total hold that aborts the run [s]");
  py::class_<SafetyRecord>(m, "SafetyRecord", "A fault that began or ended, or a reaction of the safety monitor.")
      .HS_RO(SafetyRecord, time, "[s]")
      .HS_RO(SafetyRecord, what, "fault_start, fault_end, emergency_stop, resumed or aborted")
      .HS_RO(SafetyRecord, fault, "the fault's name, or the reason of a reaction")
      .HS_RO(SafetyRecord, robot, "0, 1 or -1")
      .HS_RO(SafetyRecord, detail, "text")
      .def("__repr__", [](const SafetyRecord& r) { return "SafetyRecord(" + r.what + " at " + std::to_string(r.time) + " s: " + r.detail + ")"; });
  auto scene = py::reinterpret_borrow<py::class_<Scene>>(m.attr("Scene"));
  scene.HS_RW(Scene, faults, "list of FaultSpec (a copy: assign a new list to change it)")
      .HS_RW(Scene, safety, "SafetySettings");
  auto result = py::reinterpret_borrow<py::class_<SimulationResult>>(m.attr("SimulationResult"));
  result.HS_RO(SimulationResult, aborted, "the safety monitor ended the run with the object held")
      .HS_RO(SimulationResult, safety_log, "list of SafetyRecord: faults and the monitor's reactions");
}

}  // namespace hyperspring::bindings
