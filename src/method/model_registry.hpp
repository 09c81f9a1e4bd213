// The registry of obstacle models, keyed by name (common/registry.hpp): what
// SpringPathOptimizer dispatches through, once per optimize() call, and what the
// scenario loader, the CLI, evaluation and tuning list (through io::method_table()
// and the bound `registered("obstacle_model")`). Private.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/key_paths.hpp"
#include "common/registry.hpp"
#include "method/optimizer_driver.hpp"

namespace hyperspring::detail {

struct ModelEntry {
  std::string name;                 ///< e.g. "hyperelliptic": OptimizerSettings::model
  std::optional<ObstacleModel> id;  ///< the public enum value; none for a plug-in
  std::string method;               ///< as scenario files and the CLI name it ("baseline"); "" = name
  /// The scenario's typed `method:` coefficient sections it reads ("" = {"optimizer"}); a
  /// plug-in's declared parameters are read from its own section, `method.<name>`.
  std::vector<std::string> sections;
  std::vector<ParameterSpec> parameters;  ///< the OptimizerSettings::model_parameters it reads
  std::string doc;                        ///< one line
  void (*validate)(const OptimizerSettings&, const KeyPaths&);  // throws std::invalid_argument naming the field by keys
  OptimizerResult (*run)(const OptimizeCall&);
};

/// Every registered model, in registration order (the built-ins first).
const Registry<ModelEntry>& model_registry();
/// Adds a plug-in model (one line in its own file); std::invalid_argument for a taken name.
const ModelEntry& register_obstacle_model(ModelEntry entry);
/// The entry named `name`; throws std::invalid_argument listing the names.
const ModelEntry& find_model(const std::string& name);
/// The entry `settings` select.
const ModelEntry& selected_model(const OptimizerSettings& settings);

}  // namespace hyperspring::detail
