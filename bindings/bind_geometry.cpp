// Bindings for the geometry area (not yet written).
#include "common.hpp"

namespace hyperspring::bindings {
void bind_geometry(py::module_& /*m*/) {}
}  // namespace hyperspring::bindings
