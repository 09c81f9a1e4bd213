// Bindings for the optimizer area (not yet written).
#include "common.hpp"

namespace hyperspring::bindings {
void bind_optimizer(py::module_& /*m*/) {}
}  // namespace hyperspring::bindings
