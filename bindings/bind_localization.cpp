// Bindings of localisation and formation (bind_localization.hpp).
#include "bind_localization.hpp"

#include "declared.hpp"
#include "hyperspring/sim/scene.hpp"
#include "sim/scene_fields.hpp"

namespace hyperspring::bindings {

void bind_localization_enums(py::module_& m) {
  bind_enum<FormationControl>(m);
}

}  // namespace hyperspring::bindings
