// What the toy plug-ins of this test binary count, so the test sees they were used.
#pragma once

#include <atomic>

namespace toy {
inline std::atomic<long> robot_applies{0};     ///< ToyTeleport::apply calls
inline std::atomic<long> localizer_builds{0};  ///< ToyOracle instances made
}  // namespace toy
