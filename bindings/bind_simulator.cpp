// Bindings for the simulator area (not yet written).
#include "common.hpp"

namespace hyperspring::bindings {
void bind_simulator(py::module_& /*m*/) {}
}  // namespace hyperspring::bindings
