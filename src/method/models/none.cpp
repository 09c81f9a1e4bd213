// Obstacle model "none" (see the header) and its driver instance.
#include "method/models/none.hpp"

namespace hyperspring::detail {

OptimizerResult run_none(const OptimizeCall& call) { return run_driver<NoObstacleModel>(call); }

}  // namespace hyperspring::detail
