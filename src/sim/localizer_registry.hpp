// The registry of localisers (common/registry.hpp), in the core: Scene::validate and the
// scenario loader check localization.model against it. A plug-in's entry carries its
// factory; the built-ins' code needs the Box2D world, so the simulator component builds
// them (make_localizer, localizer.cpp) from their enum value. Private.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/registry.hpp"
#include "hyperspring/sim/scene.hpp"

namespace hyperspring::detail {

class Localizer;  // sim/localizer.hpp

struct LocalizerEntry {
  std::string name;                          ///< LocalizationSettings::model, e.g. "map_correction"
  std::optional<LocalizationModel> id;       ///< a built-in's enum value; none for a plug-in
  std::vector<ParameterSpec> parameters;     ///< declared for listing; a built-in's are LocalizationSettings fields
  std::string doc;                           ///< one line
  std::unique_ptr<Localizer> (*make)(const Scene&);  ///< a plug-in's factory; null for a built-in
};

const Registry<LocalizerEntry>& localizer_registry();
/// Adds a plug-in localiser (it must have a factory); std::invalid_argument for a taken name.
const LocalizerEntry& register_localizer(LocalizerEntry entry);
/// The entry `settings` select; std::invalid_argument "localization.model must be one of ...".
const LocalizerEntry& selected_localizer(const LocalizationSettings& settings);

}  // namespace hyperspring::detail
