// The registered obstacle models. A new model is one file under models/ and one
// registration line: here for a built-in, in its own file for a plug-in.
#include "method/model_registry.hpp"

#include "common/validation.hpp"
#include "method/models/adaptive.hpp"
#include "method/models/compression_spring.hpp"
#include "method/models/hyperelliptic.hpp"
#include "method/models/none.hpp"

namespace hyperspring {

namespace detail {

namespace {
Registry<ModelEntry>& models() {
  static Registry<ModelEntry> registry = [] {
    Registry<ModelEntry> r("obstacle model");
    r.add({"hyperelliptic", ObstacleModel::hyperelliptic, "hyperelliptic", {"potential", "optimizer"}, {},
           "the paper's hyperelliptic potential (Eqs. 1-5)", &HyperellipticModel::validate, &run_hyperelliptic});
    r.add({"compression_spring", ObstacleModel::compression_spring, "baseline", {"baseline", "optimizer"}, {},
           "the shape-blind compression-spring baseline", &CompressionSpringModel::validate,
           &run_compression_spring});
    r.add({"none", ObstacleModel::none, "none", {"optimizer"}, {}, "springs only (the preplanned path, smoothed)",
           &NoObstacleModel::validate, &run_none});
    r.add({"adaptive", ObstacleModel::adaptive, "adaptive", {"potential", "optimizer", "adaptive"}, {},
           "adapted coefficients, self-check and escalation", &AdaptiveModel::validate, &run_adaptive});
    return r;
  }();
  return registry;
}
}  // namespace

const Registry<ModelEntry>& model_registry() { return models(); }

const ModelEntry& register_obstacle_model(ModelEntry entry) {
  if (entry.method.empty()) entry.method = entry.name;
  if (entry.sections.empty()) entry.sections = {"optimizer"};
  if (!entry.validate || !entry.run) throw_invalid("obstacle model '" + entry.name + "': validate and run are required");
  if (models().find(entry.name)) throw_invalid("obstacle model '" + entry.name + "' is already registered");
  for (const ModelEntry& m : models().entries())
    if (m.method == entry.method) throw_invalid("obstacle model method name '" + entry.method + "' is already registered");
  return models().add(std::move(entry));
}

const ModelEntry& find_model(const std::string& name) { return models().get(name, "model"); }

const ModelEntry& selected_model(const OptimizerSettings& settings) { return find_model(settings.model.name()); }

}  // namespace detail

const char* choice_name(ObstacleModel model) { return obstacle_model_name(model); }

std::vector<std::string> obstacle_model_names() { return detail::model_registry().names(); }

const char* obstacle_model_name(ObstacleModel model) {
  for (const detail::ModelEntry& m : detail::model_registry().entries())
    if (m.id && model == *m.id) return m.name.c_str();
  throw_invalid("model must be one of " + detail::model_registry().listed() + ", got enum value " +
                std::to_string(static_cast<int>(model)));
}

ObstacleModel obstacle_model_from_name(const std::string& name) {
  const detail::ModelEntry& m = detail::find_model(name);
  if (!m.id) throw_invalid("model '" + name + "' is a plug-in without an ObstacleModel value; select it by name");
  return *m.id;
}

std::string selected_model_name(const OptimizerSettings& settings) { return settings.model.name(); }

}  // namespace hyperspring
