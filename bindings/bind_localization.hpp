// Bindings of the localisation and
// formation enums (the localisation part of SimulationResult is declared in sim/result_fields.hpp).
#pragma once

#include "common.hpp"
#include "hyperspring/sim/simulator.hpp"

namespace hyperspring::bindings {

/// FormationControl (before the settings that use them).
void bind_localization_enums(py::module_& m);

}  // namespace hyperspring::bindings
