// Issue 17's bindings (bind_localization.hpp).
#include "bind_localization.hpp"

#include "hyperspring/sim/scene.hpp"

namespace hyperspring::bindings {

void bind_localization_enums(py::module_& m) {
  py::enum_<LocalizationModel>(m, "LocalizationModel", "How the believed pose is formed (docs/simulator.md).")
      .value("open_loop_drift", LocalizationModel::open_loop_drift, "odometry only: believed = true + drift")
      .value("map_correction", LocalizationModel::map_correction,
             "odometry registered against the prior map from the robot's scan (skipped while drift is 0)")
      .value("ekf", LocalizationModel::ekf,
             "the same registration weighed by an SE(2) EKF: chi-square gated per direction, laser odometry "
             "(skipped while drift is 0)");
  py::enum_<FormationControl>(m, "FormationControl", "How robot 2's position is known (docs/simulator.md).")
      .value("automatic", FormationControl::automatic, "relative whenever localisation drifts, else independent")
      .value("independent", FormationControl::independent, "each robot its own global estimate")
      .value("relative", FormationControl::relative,
             "robot 2 = robot 1 + C along the heading measured at the supports, with compliance");

}

void bind_ekf_settings(py::module_& m) {
  py::class_<LocalizationSettings> c = py::reinterpret_borrow<py::class_<LocalizationSettings>>(m.attr("LocalizationSettings"));
  c.HS_RW(LocalizationSettings, ekf_gating, "ekf: reject registration directions failing the chi-square gate")
      .HS_RW(LocalizationSettings, ekf_gate, "ekf: chi-square threshold per direction (1 dof), > 0")
      .HS_RW(LocalizationSettings, ekf_measurement_floor, "ekf: smallest registration sigma per direction [m], > 0")
      .HS_RW(LocalizationSettings, ekf_laser_odometry, "ekf: fuse scan-to-scan motion with the odometry");
}

void bind_localization_result(py::class_<SimulationResult>& result) {
  result
      // Deliberately one field per line, as the rest of SimulationResult in bind_simulator.cpp.
      .HS_RO(SimulationResult, localization_error, "(T, 2) |believed - true| position of robots 1, 2 [m]")
      .HS_RO(SimulationResult, object_localization_error, "(T, 2) |believed - true| object centre [m], heading [rad]")
      .HS_RO(SimulationResult, localization_rejections, "(T,) map registrations rejected in each period")
      .HS_RO(SimulationResult, final_believed_position_error, "|believed centre - goal| at the end [m]")
      .HS_RO(SimulationResult, final_believed_heading_error, "[rad]")
      .HS_RO(SimulationResult, final_localization_error, "|believed - true| object centre at the end [m]")
      .HS_RO(SimulationResult, final_localization_heading_error, "[rad]")
      .HS_RO(SimulationResult, max_localization_error, "largest robot position error [m]")
      .HS_RO(SimulationResult, localization_corrections, "map registrations accepted")
      .HS_RO(SimulationResult, localization_partial, "accepted with a direction unobserved")
      .HS_RO(SimulationResult, localization_rejected_few_points, "")
      .HS_RO(SimulationResult, localization_rejected_map_mismatch, "")
      .HS_RO(SimulationResult, localization_rejected_degenerate, "")
      .HS_RO(SimulationResult, localization_gated, "ekf: registration directions rejected by the chi-square gate")
      .HS_RO(SimulationResult, localization_unobserved, "ekf: registration directions left to odometry")
      .HS_RO(SimulationResult, localization_laser_odometry, "ekf: scan-to-scan motions fused")
      .HS_RO(SimulationResult, localization_std,
             "(T, 6) believed sigma_x, sigma_y [m], sigma_theta [rad] of robot 1, then robot 2")
      .HS_RO(SimulationResult, final_localization_covariance,
             "(6, 3) believed covariance (x, y, theta) of robot 1 (rows 0-2), robot 2 (rows 3-5) at the end")
      .HS_RO(SimulationResult, localization_model, "open_loop_drift, map_correction or ekf (what ran)")
      .HS_RO(SimulationResult, relative_formation, "robot 2 formed from relative geometry");
}

}  // namespace hyperspring::bindings
