// The divisor of Normalization (Sec. III-A-3), shared by every obstacle model.
#pragma once

#include <Eigen/Core>

#include "hyperspring/method/hyperelliptic_potential.hpp"

namespace hyperspring::detail {

/// active: the number of pushing points (1 if none); all_points: every point given
/// (1 if none); sum: 1.
inline double normalization_divisor(Normalization n, int active, Eigen::Index total_points) {
  switch (n) {
    case Normalization::active: return active > 0 ? active : 1.0;
    case Normalization::all_points: return total_points > 0 ? double(total_points) : 1.0;
    case Normalization::sum: break;
  }
  return 1.0;
}

}  // namespace hyperspring::detail
