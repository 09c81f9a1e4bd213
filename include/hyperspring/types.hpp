// Common types of hyperspring. Conventions: SI units (metres, radians), world
// frame x right / y up, angles counter-clockwise; a pose is (x, y, θ); point
// sets and paths are N×2 row-major double matrices, one point per row, so a
// C-contiguous NumPy float64 (N, 2) array maps onto them without a copy.
#pragma once

#include <Eigen/Core>

namespace hyperspring {

/// N×2 row-major matrix of points or a path, metres.
using RowMatrixX2d = Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>;
/// Read-only view on N×2 points; binds to a C-contiguous float64 array without a copy.
using PointsRef = Eigen::Ref<const RowMatrixX2d>;
/// A planar pose (x [m], y [m], θ [rad]).
using Pose2 = Eigen::Vector3d;
using Eigen::Matrix2d;
using Eigen::Vector2d;
using Eigen::VectorXd;

/// π, the library's one spelling of it.
inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTwoPi = 2.0 * kPi;

}  // namespace hyperspring

namespace hyperspring {
/// N×3 row-major matrix of poses (x [m], y [m], θ [rad]), one per row.
using PoseMatrix = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
using PosesRef = Eigen::Ref<const PoseMatrix>;
}  // namespace hyperspring
