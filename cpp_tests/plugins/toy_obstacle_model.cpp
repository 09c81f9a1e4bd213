// An obstacle-model plug-in: a model class (method/obstacle_model.hpp), its run function and
// one registration line.
#include "method/model_registry.hpp"
#include "plugins/toys.hpp"

namespace toys {

std::atomic<long> toy_obstacle_pushes{0};

namespace {

namespace hd = hyperspring::detail;
using hyperspring::Vector2d;

// Pushes robot 1 by +y `gain` at every update, whatever the obstacles.
class ToyShift {
 public:
  static constexpr const char* kName = "toy_shift";
  static constexpr const char* kDoc = "a constant push along +y (a test plug-in)";
  static constexpr const char* kParameters[] = {"gain"};
  static constexpr bool kPushes = true;
  static void validate(const hyperspring::OptimizerSettings&, const hyperspring::KeyPaths&) {}

  explicit ToyShift(const hd::ModelInputs& in) {
    const auto it = in.settings.model_parameters.find("gain");
    gain_ = it == in.settings.model_parameters.end() ? 0.01 : it->second;
  }
  hd::PushShares push(Eigen::Index, const Vector2d&, const Vector2d&) {
    ++toy_obstacle_pushes;
    hd::PushShares s;
    s.robot1 = Vector2d(0.0, gain_);
    return s;
  }
  hd::PoseDiagnostics diagnose(Eigen::Index, const Vector2d&, const Vector2d&) { return {}; }

 private:
  double gain_ = 0.01;
};

hyperspring::OptimizerResult run_toy(const hd::OptimizeCall& call) { return hd::run_driver<ToyShift>(call); }

// The registration line.
const bool registered = (hd::register_obstacle_model(hd::model_entry<ToyShift>(&run_toy)), true);

}  // namespace
}  // namespace toys
