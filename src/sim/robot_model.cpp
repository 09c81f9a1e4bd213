// The registry of robot models: one line per model.
#include "sim/robot_model.hpp"

#include <string>

#include "common/validation.hpp"

namespace hyperspring::detail {

namespace {

struct Entry {
  const char* name;
  std::unique_ptr<RobotModel> (*make)(const Scene&);
};

// One line per model (a new model: its file plus one line here).
constexpr Entry kRegistry[] = {
    {"omni", &make_omni_disc_robot},
};

}  // namespace

std::unique_ptr<RobotModel> make_robot_model(const Scene& scene, const std::string& drive) {
  for (const Entry& e : kRegistry)
    if (drive == e.name) return e.make(scene);
  std::string known;
  for (const Entry& e : kRegistry) known += std::string(known.empty() ? "" : ", ") + e.name;
  throw_invalid("robot.drive: unknown robot model '" + drive + "' (known: " + known + ")");
}

std::vector<std::string> robot_model_names() {
  std::vector<std::string> names;
  for (const Entry& e : kRegistry) names.emplace_back(e.name);
  return names;
}

}  // namespace hyperspring::detail
