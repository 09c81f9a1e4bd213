// Private: the simulator's random streams. Every stream is an std::mt19937_64
// seeded from Scene::seed through splitmix64 with a fixed stream number, so the
// streams are independent and each part of the simulator owns its own (the
// lasers and scan() in LaserSensor, the drifts in Odometry). Uniforms use 53
// bits and normals our own Box–Muller, so results do not depend on the
// standard library's distributions. The stream numbers are part of the result
// fingerprint: never renumber them, add new streams after the last one.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

#include "hyperspring/types.hpp"

namespace hyperspring::detail {

/// Stream numbers (seed derivation), fixed.
enum class Stream : std::uint64_t {
  laser_robot1 = 1,
  laser_robot2 = 2,
  external_scan = 3,  ///< Simulator::scan() from outside the loop
  drift_robot1 = 4,
  drift_robot2 = 5,
  correction_robot1 = 6,  ///< the registration scans of map correction
  correction_robot2 = 7,
  relative_heading = 8,   ///< the supports' relative-heading measurement
  movers = 9,             ///< the movers' motion models (one sub-stream per mover)
};

inline std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// Seed of one stream of a scene seed.
inline std::uint64_t stream_seed(std::uint64_t seed, Stream stream) {
  return splitmix64(seed ^ splitmix64(static_cast<std::uint64_t>(stream)));
}

/// Uniform in [0, 1) with 53 random bits, the same on every platform.
inline double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

/// Standard normal by Box–Muller (one value per call, two uniforms drawn).
inline double standard_normal(std::mt19937_64& rng) {
  const double u1 = 1.0 - uniform01(rng);  // (0, 1]
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

}  // namespace hyperspring::detail
