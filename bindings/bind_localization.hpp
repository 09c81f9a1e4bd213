// Issue 17's bindings, kept apart from bind_simulator.cpp: the localisation and
// formation enums, and the localisation part of SimulationResult.
#pragma once

#include "common.hpp"
#include "hyperspring/sim/simulator.hpp"

namespace hyperspring::bindings {

/// LocalizationModel and FormationControl (before the settings that use them).
void bind_localization_enums(py::module_& m);
/// The localisation error series, final errors and registration counts of SimulationResult.
/// The ekf model's LocalizationSettings fields (after LocalizationSettings is bound).
void bind_ekf_settings(py::module_& m);
void bind_localization_result(py::class_<SimulationResult>& result);

}  // namespace hyperspring::bindings
