// Compiled with only include/ (and Eigen) on the include path — no src/ — by
// cpp_tests/CMakeLists.txt: the installed method headers are API only and
// compile alone. Uses a little of each so that the declarations are instantiated.
#include "hyperspring/method/hyperelliptic_potential.hpp"
#include "hyperspring/method/spring_path_optimizer.hpp"

namespace {
[[maybe_unused]] double uses_the_api(const hyperspring::HyperellipticPotential& pot,
                                     const hyperspring::OptimizerSettings& s) {
  return pot.a() + pot.robot_distance() + s.k + static_cast<double>(hyperspring::obstacle_model_names().size());
}
}  // namespace
