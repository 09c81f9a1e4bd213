// Bindings of the localisation and formation enums, and the localisation part of SimulationResult.
#pragma once

#include "common.hpp"
#include "hyperspring/sim/simulator.hpp"

namespace hyperspring::bindings {

/// LocalizationModel and FormationControl (before the settings that use them).
void bind_localization_enums(py::module_& m);
/// The localisation error series, final errors and registration counts of SimulationResult.
void bind_localization_result(py::class_<SimulationResult>& result);

}  // namespace hyperspring::bindings
