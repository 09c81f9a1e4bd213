// A robot-model plug-in: a class derived from RobotModel and one registration line.
#include "plugins/toys.hpp"
#include "sim/robot_model.hpp"

namespace toys {

std::atomic<long> toy_robot_steps{0};

namespace {

namespace hd = hyperspring::detail;

// The omnidirectional disc under another name, counting its physics steps.
class ToyOmni final : public hd::RobotModel {
 public:
  explicit ToyOmni(const hyperspring::Scene& scene) : inner_(hd::make_omni_disc_robot(scene)) {}
  const char* name() const override { return "toy_omni"; }
  hd::RobotFootprint footprint() const override { return inner_->footprint(); }
  hyperspring::Pose2 true_pose(const hd::RobotWorld& world, int robot) const override {
    return inner_->true_pose(world, robot);
  }
  void command(const hd::SupportCommand& c, const std::array<hyperspring::Pose2, 2>& believed) override {
    inner_->command(c, believed);
  }
  void apply(hd::RobotWorld& world, double dt) override {
    ++toy_robot_steps;
    inner_->apply(world, dt);
  }

 private:
  std::unique_ptr<hd::RobotModel> inner_;
};

std::unique_ptr<hd::RobotModel> make_toy(const hyperspring::Scene& scene) { return std::make_unique<ToyOmni>(scene); }
void validate_toy(const hyperspring::RobotSpec&) {}

// The registration line.
const bool registered = (hd::register_robot_model({"toy_omni", "the omni disc, counting steps", &make_toy, &validate_toy}), true);

}  // namespace
}  // namespace toys
