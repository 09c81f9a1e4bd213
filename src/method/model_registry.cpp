// The registered obstacle models. A new built-in model is one file under models/ and one
// line in the list below (plus its #include); a plug-in registers itself from its own file
// (register_obstacle_model).
#include "method/model_registry.hpp"

#include "method/method_fields.hpp"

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
    r.add(model_entry<HyperellipticModel>(&run_hyperelliptic));
    r.add(model_entry<CompressionSpringModel>(&run_compression_spring));
    r.add(model_entry<NoObstacleModel>(&run_none));
    r.add(model_entry<AdaptiveModel>(&run_adaptive));
    return r;
  }();
  return registry;
}
}  // namespace

const Registry<ModelEntry>& model_registry() { return models(); }

const ModelEntry& register_obstacle_model(ModelEntry entry) {
  if (!entry.validate || !entry.run) throw_invalid(std::string("obstacle model '") + entry.name + "': validate and run are required");
  if (entry.id) throw_invalid(std::string("obstacle model '") + entry.name + "': a plug-in has no ObstacleModel value");
  return models().add(std::move(entry));
}

const ModelEntry& find_model(const std::string& name) { return models().get(name, "model"); }

const std::vector<std::string>& obstacle_model_names_ref() { return models().names(); }

const ModelEntry& find_model(ObstacleModel id) {
  for (const ModelEntry& m : model_registry().entries())
    if (m.id && id == *m.id) return m;
  throw_invalid("model must be one of " + model_registry().listed() + ", got enum value " + std::to_string(static_cast<int>(id)));
}

const ModelEntry& selected_model(const OptimizerSettings& settings) {
  return find_model(settings.model.name());
}

}  // namespace detail

std::vector<std::string> obstacle_model_names() { return detail::model_registry().names(); }

const char* obstacle_model_name(ObstacleModel model) { return detail::find_model(model).name; }

ObstacleModel obstacle_model_from_name(const std::string& name) {
  const detail::ModelEntry& m = detail::find_model(name);
  if (!m.id) throw_invalid("model '" + name + "' is a plug-in without an ObstacleModel value");
  return *m.id;
}

std::string selected_model_name(const OptimizerSettings& settings) { return detail::selected_model(settings).name; }

}  // namespace hyperspring
