// The registry of obstacle models, keyed by name: what SpringPathOptimizer
// dispatches through, once per optimize() call. Private.
#pragma once

#include <string>
#include <vector>

#include "method/optimizer_driver.hpp"

namespace hyperspring::detail {

struct ModelEntry {
  const char* name;  ///< e.g. "hyperelliptic"
  ObstacleModel id;  ///< the public enum value
  void (*validate)(const OptimizerSettings&);  // throws std::invalid_argument naming the field
  OptimizerResult (*run)(const OptimizeCall&);
};

/// Every registered model, in registration order.
const std::vector<ModelEntry>& model_registry();
/// The entry named `name`; throws std::invalid_argument listing the names.
const ModelEntry& find_model(const std::string& name);
/// The entry of an enum value; throws std::invalid_argument listing the names.
const ModelEntry& find_model(ObstacleModel id);

/// A registry entry for model class M (its kName, kId, validate and run function).
template <class M>
ModelEntry model_entry(OptimizerResult (*run)(const OptimizeCall&)) {
  return {M::kName, M::kId, &M::validate, run};
}

}  // namespace hyperspring::detail
