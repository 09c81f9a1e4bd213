// The registry of robot models: one line per built-in model.
#include "sim/robot_model.hpp"

#include <string>

#include "common/validation.hpp"

namespace hyperspring::detail {

namespace {
Registry<RobotModelEntry>& models() {
  static Registry<RobotModelEntry> registry = [] {
    Registry<RobotModelEntry> r("robot model");
    r.add({"omni", {}, "omnidirectional disc: the support point driven directly", &make_omni_disc_robot,
           &validate_omni_disc_robot});
    r.add({"differential_offset", {}, "differential drive with the support ahead of the axle (robots.differential)",
           &make_differential_offset_robot, &validate_differential_offset_robot});
    return r;
  }();
  return registry;
}
}  // namespace

const Registry<RobotModelEntry>& robot_model_registry() { return models(); }

const RobotModelEntry& register_robot_model(RobotModelEntry entry) {
  if (!entry.make || !entry.validate) throw_invalid("robot model '" + entry.name + "': make and validate are required");
  return models().add(std::move(entry));
}

std::unique_ptr<RobotModel> make_robot_model(const Scene& scene, const std::string& drive) {
  return models().get(drive, "robots.drive").make(scene);
}

void validate_robot_drive(const RobotSpec& robot) {
  models().get(robot.drive, "robots.drive");
  // Every registered model checks its own parameters whichever drive is selected, so that a
  // scene stays valid when only its drive is switched (as the optimiser's model settings).
  for (const RobotModelEntry& e : models().entries()) e.validate(robot);
}

std::vector<std::string> robot_model_names() { return models().names(); }

}  // namespace hyperspring::detail
