// The registry of robot models: one line per model.
#include "sim/robot_model.hpp"

#include <string>

#include "common/validation.hpp"

namespace hyperspring::detail {

namespace {

struct Entry {
  const char* name;
  std::unique_ptr<RobotModel> (*make)(const Scene&);
  void (*validate)(const RobotSpec&);  // the model's own parameters; std::invalid_argument naming them
};

// One line per model (a new model: its file plus one line here).
constexpr Entry kRegistry[] = {
    {"omni", &make_omni_disc_robot, &validate_omni_disc_robot},
    {"differential_offset", &make_differential_offset_robot, &validate_differential_offset_robot},
};

}  // namespace

[[noreturn]] static void throw_unknown(const std::string& drive) {
  std::string known;
  for (const Entry& e : kRegistry) known += std::string(known.empty() ? "" : ", ") + e.name;
  throw_invalid("robots.drive: unknown robot model '" + drive + "' (known: " + known + ")");
}

std::unique_ptr<RobotModel> make_robot_model(const Scene& scene, const std::string& drive) {
  for (const Entry& e : kRegistry)
    if (drive == e.name) return e.make(scene);
  throw_unknown(drive);
}

void validate_robot_drive(const RobotSpec& robot) {
  bool known = false;
  for (const Entry& e : kRegistry) known = known || robot.drive == e.name;
  if (!known) throw_unknown(robot.drive);
  // Every registered model checks its own parameters whichever drive is selected, so that a
  // scene stays valid when only its drive is switched (as the optimiser's model settings).
  for (const Entry& e : kRegistry) e.validate(robot);
}

std::vector<std::string> robot_model_names() {
  std::vector<std::string> names;
  for (const Entry& e : kRegistry) names.emplace_back(e.name);
  return names;
}

}  // namespace hyperspring::detail
