// The registry of obstacle models, keyed by name (common/registry.hpp): what
// SpringPathOptimizer dispatches through, once per optimize() call, and what Python lists
// (`hyperspring.io.registered("obstacle_model")`). Private.
#pragma once

#include <optional>
#include <string>
#include <iterator>
#include <type_traits>
#include <vector>

#include "common/key_paths.hpp"
#include "common/registry.hpp"
#include "method/optimizer_driver.hpp"

namespace hyperspring::detail {

struct ModelEntry {
  const char* name;  ///< e.g. "hyperelliptic"; a static string
  std::optional<ObstacleModel> id;  ///< the public enum value; none for a plug-in reached by name only
  std::vector<std::string> parameters;  ///< the OptimizerSettings::model_parameters keys it reads
  void (*validate)(const OptimizerSettings&, const KeyPaths&);  // throws std::invalid_argument naming the field by keys
  OptimizerResult (*run)(const OptimizeCall&);
  const char* doc = "";  ///< one line (M::kDoc)
};

/// Every registered model, in registration order (the built-ins first).
const Registry<ModelEntry>& model_registry();
/// Adds a plug-in model: one line in its own file, `register_obstacle_model(model_entry<M>(&run))`.
/// std::invalid_argument for a taken or empty name.
const ModelEntry& register_obstacle_model(ModelEntry entry);
/// The entry named `name`; throws std::invalid_argument listing the names.
const ModelEntry& find_model(const std::string& name);
/// The entry of an enum value; throws std::invalid_argument listing the names.
const ModelEntry& find_model(ObstacleModel id);
/// The entry `settings` select (settings.model).
const ModelEntry& selected_model(const OptimizerSettings& settings);

/// M::kParameters if the model declares it (a list of names), else none.
template <class M, class = void>
struct ModelParameters {
  static std::vector<std::string> get() { return {}; }
};
template <class M>
struct ModelParameters<M, std::void_t<decltype(M::kParameters)>> {
  static std::vector<std::string> get() { return {std::begin(M::kParameters), std::end(M::kParameters)}; }
};
/// M::kId if the model declares one, else none.
template <class M, class = void>
struct ModelId {
  static std::optional<ObstacleModel> get() { return std::nullopt; }
};
template <class M>
struct ModelId<M, std::void_t<decltype(M::kId)>> {
  static std::optional<ObstacleModel> get() { return M::kId; }
};

/// M::kDoc if the model declares it, else "".
template <class M, class = void>
struct ModelDoc {
  static const char* get() { return ""; }
};
template <class M>
struct ModelDoc<M, std::void_t<decltype(M::kDoc)>> {
  static const char* get() { return M::kDoc; }
};

/// A registry entry for model class M: its kName, its kId, kParameters and kDoc if it
/// declares them, its validate and its run function.
template <class M>
ModelEntry model_entry(OptimizerResult (*run)(const OptimizeCall&)) {
  return {M::kName, ModelId<M>::get(), ModelParameters<M>::get(), &M::validate, run, ModelDoc<M>::get()};
}

}  // namespace hyperspring::detail
