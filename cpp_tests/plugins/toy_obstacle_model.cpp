// A toy obstacle model as a plug-in writes one: one file and one registration line.
// "toy_push" pushes every pathway point of both robots by `gain` [m] along +y once any
// obstacle point is given (a constant push: easy to see in the result).
#include "method/model_registry.hpp"
#include "method/obstacle_model.hpp"

namespace toy {

using namespace hyperspring;
using namespace hyperspring::detail;

class ToyPush {
 public:
  static constexpr bool kPushes = true;
  static void validate(const OptimizerSettings&, const KeyPaths&) {}

  explicit ToyPush(const ModelInputs& in)
      : push_(in.obstacles.rows() > 0 ? gain(in.settings) : 0.0) {}
  PushShares push(Eigen::Index, const Vector2d&, const Vector2d&) { return {Vector2d(0, push_), Vector2d(0, push_)}; }
  PoseDiagnostics diagnose(Eigen::Index, const Vector2d&, const Vector2d&) {
    PoseDiagnostics d;
    d.force = Vector2d(0, 2 * push_);
    d.active = push_ > 0 ? 1 : 0;
    return d;
  }

 private:
  static double gain(const OptimizerSettings& s) {
    const auto it = s.model_parameters.find("gain");
    return it == s.model_parameters.end() ? 0.01 : it->second;
  }
  double push_;
};

OptimizerResult run_toy_push(const OptimizeCall& call) { return run_driver<ToyPush>(call); }

// The registration line.
const bool kRegistered = (register_obstacle_model({"toy_push", std::nullopt, "", {}, {{"gain", 0.01, 0.0, 0.1, "m", "constant push along +y"}},
                                                   "a constant push (a test plug-in)", &ToyPush::validate, &run_toy_push}),
                          true);

}  // namespace toy
