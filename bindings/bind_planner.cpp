// Bindings for the planner area (not yet written).
#include "common.hpp"

namespace hyperspring::bindings {
void bind_planner(py::module_& /*m*/) {}
}  // namespace hyperspring::bindings
