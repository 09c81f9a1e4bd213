// Private: the localisers' names and docs (localization.model's allowed values), in the core so
// that scene validation and the scenario reader know them without the simulator component.
// Each name's factory lives with the simulator (localizer.hpp: register_localizer adds both).
#pragma once

#include <string>
#include <vector>

#include "common/registry.hpp"

namespace hyperspring::detail {

struct LocalizerInfo {
  std::string name;
  std::string doc;
};

/// Every registered localiser's name and doc, in registration order (the built-ins first).
Registry<LocalizerInfo>& localizer_infos();
/// Names of the registered localisers (localization.model's allowed values).
const std::vector<std::string>& localizer_names();

}  // namespace hyperspring::detail
