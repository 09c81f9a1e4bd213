// The registry of robot models: one line per built-in model; plug-ins add themselves.
#include "sim/robot_model.hpp"

#include <string>

#include "common/validation.hpp"

namespace hyperspring::detail {

namespace {

Registry<RobotModelEntry>& robot_models() {
  static Registry<RobotModelEntry> registry = [] {
    Registry<RobotModelEntry> r("robot model");
    r.add({"omni", "omnidirectional disc: the support point is driven directly", &make_omni_disc_robot,
           &validate_omni_disc_robot});
    r.add({"differential_offset", "differential drive with the support point ahead of the axle",
           &make_differential_offset_robot, &validate_differential_offset_robot});
    return r;
  }();
  return registry;
}

[[noreturn]] void throw_unknown(const std::string& drive) {
  throw_invalid("robots.drive: unknown robot model '" + drive + "' (known: " + robot_models().listed() + ")");
}

}  // namespace

const Registry<RobotModelEntry>& robot_model_registry() { return robot_models(); }

const RobotModelEntry& register_robot_model(RobotModelEntry entry) {
  if (!entry.make || !entry.validate) throw_invalid("robot model '" + entry.name + "': make and validate are required");
  return robot_models().add(std::move(entry));
}

std::unique_ptr<RobotModel> make_robot_model(const Scene& scene, const std::string& drive) {
  if (const RobotModelEntry* e = robot_models().find(drive)) return e->make(scene);
  throw_unknown(drive);
}

void validate_robot_drive(const RobotSpec& robot) {
  if (!robot_models().find(robot.drive)) throw_unknown(robot.drive);
  // Every registered model checks its own parameters whichever drive is selected, so that a
  // scene stays valid when only its drive is switched (as the optimiser's model settings).
  for (const RobotModelEntry& e : robot_models().entries()) e.validate(robot);
}

const std::vector<std::string>& robot_model_names() { return robot_models().names(); }

}  // namespace hyperspring::detail
