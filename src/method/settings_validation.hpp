// The optimiser's settings rules with the fields named by `keys` (Scene::validate
// names them as a scenario file does). validate(const OptimizerSettings&) is this
// with bare names. Private.
#pragma once

#include "common/key_paths.hpp"
#include "hyperspring/method/spring_path_optimizer.hpp"

namespace hyperspring::detail {

void validate_optimizer(const OptimizerSettings& settings, const KeyPaths& keys);

}  // namespace hyperspring::detail
