// The localisers' names and docs (localizer_registry.hpp): one line per built-in model.
#include "sim/localizer_registry.hpp"

namespace hyperspring::detail {

Registry<LocalizerInfo>& localizer_infos() {
  static Registry<LocalizerInfo> registry = [] {
    Registry<LocalizerInfo> r("localiser");
    r.add({"map_correction", "odometry registered against the prior map from the robot's scan (skipped while drift is 0)"});
    r.add({"open_loop_drift", "odometry only: believed = true + drift"});
    r.add({"ekf",
           "the same registration weighed by an SE(2) EKF: chi-square gated per direction, laser odometry "
           "(skipped while drift is 0)"});
    return r;
  }();
  return registry;
}

const std::vector<std::string>& localizer_names() { return localizer_infos().names(); }

}  // namespace hyperspring::detail
