// The registered localisers: one line per built-in.
#include "sim/localizer_registry.hpp"

#include "common/validation.hpp"

namespace hyperspring {

namespace detail {

namespace {
Registry<LocalizerEntry>& localizers() {
  static Registry<LocalizerEntry> registry = [] {
    Registry<LocalizerEntry> r("localizer");
    r.add({"open_loop_drift", LocalizationModel::open_loop_drift, {},
           "odometry only: believed = true + accumulated drift (the paper's setting)", nullptr});
    r.add({"map_correction", LocalizationModel::map_correction, {},
           "odometry corrected by scan-to-prior-map registration at correction_rate", nullptr});
    return r;
  }();
  return registry;
}
}  // namespace

const Registry<LocalizerEntry>& localizer_registry() { return localizers(); }

const LocalizerEntry& register_localizer(LocalizerEntry entry) {
  if (!entry.make) throw_invalid("localizer '" + entry.name + "': a plug-in needs a factory (make)");
  if (entry.id) throw_invalid("localizer '" + entry.name + "': a plug-in has no LocalizationModel value");
  return localizers().add(std::move(entry));
}

const LocalizerEntry& selected_localizer(const LocalizationSettings& settings) {
  return localizers().get(settings.model.name(), "localization.model");
}

}  // namespace detail

const char* choice_name(LocalizationModel model) {
  for (const detail::LocalizerEntry& e : detail::localizer_registry().entries())
    if (e.id && *e.id == model) return e.name.c_str();
  throw_invalid("localization.model must be one of " + detail::localizer_registry().listed() + ", got enum value " +
                std::to_string(static_cast<int>(model)));
}

}  // namespace hyperspring
