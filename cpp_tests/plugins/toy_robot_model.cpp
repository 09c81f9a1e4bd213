// A toy robot model as a plug-in writes one: one file and one registration line.
// "toy_teleport" is the omnidirectional disc without limits: the body velocity is the
// tracker's command, at once.
#include "sim/robot_model.hpp"
#include "toys.hpp"

namespace toy {

using namespace hyperspring;
using namespace hyperspring::detail;

class ToyTeleport final : public RobotModel {
 public:
  explicit ToyTeleport(const Scene& scene) : spec_(scene.robot), heading_(scene.start.z()) {}
  const char* name() const override { return "toy_teleport"; }
  RobotFootprint footprint() const override { return RobotFootprint{spec_.radius, spec_.mass}; }
  Pose2 true_pose(const RobotWorld& world, int robot) const override {
    const Vector2d p = world.robot_position(robot);
    return Pose2(p.x(), p.y(), heading_);
  }
  void command(const SupportCommand& command, const std::array<Pose2, 2>&) override { target_ = command.velocity; }
  void apply(RobotWorld& world, double) override {
    ++robot_applies;
    for (int i = 0; i < 2; ++i) world.set_robot_velocity(i, target_[static_cast<std::size_t>(i)]);
  }
  std::vector<double> actuators() const override { return {target_[0].x(), target_[0].y(), target_[1].x(), target_[1].y()}; }

 private:
  RobotSpec spec_;
  double heading_;
  std::array<Vector2d, 2> target_{{Vector2d::Zero(), Vector2d::Zero()}};
};

std::unique_ptr<RobotModel> make_toy_teleport(const Scene& scene) { return std::make_unique<ToyTeleport>(scene); }
void validate_toy_teleport(const RobotSpec&) {}

// The registration line.
const bool kRegistered = (register_robot_model({"toy_teleport", {}, "the disc without limits (a test plug-in)",
                                                &make_toy_teleport, &validate_toy_teleport}),
                          true);

}  // namespace toy
