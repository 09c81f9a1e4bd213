// A localiser plug-in: a class derived from Localizer and one registration line.
#include "plugins/toys.hpp"
#include "sim/localizer.hpp"

namespace toys {

std::atomic<long> toy_localizer_advances{0};

namespace {

namespace hd = hyperspring::detail;

// The open-loop drift model under another name, counting its odometry updates.
class ToyLocalizer final : public hd::Localizer {
 public:
  explicit ToyLocalizer(const hyperspring::Scene& scene) : inner_(hd::make_open_loop_localizer(scene)) {}
  const char* name() const override { return "toy_counting"; }
  hyperspring::Pose2 believed(int robot, const hyperspring::Pose2& true_pose) const override {
    return inner_->believed(robot, true_pose);
  }
  void advance(const std::array<double, 2>& distance) override {
    ++toy_localizer_advances;
    inner_->advance(distance);
  }
  bool correct(long step, const hd::Box2dWorld& world, const std::array<hyperspring::Pose2, 2>& truth,
               int* rejected) override {
    return inner_->correct(step, world, truth, rejected);
  }
  const hd::LocalizationStats& stats() const override { return inner_->stats(); }
  double variance(int robot) const override { return inner_->variance(robot); }

 private:
  std::unique_ptr<hd::Localizer> inner_;
};

std::unique_ptr<hd::Localizer> make_toy(const hyperspring::Scene& scene) {
  return std::make_unique<ToyLocalizer>(scene);
}

// The registration line.
const bool registered = (hd::register_localizer({"toy_counting", "open-loop drift, counting updates", &make_toy}), true);

}  // namespace
}  // namespace toys
