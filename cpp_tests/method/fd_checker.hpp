// One finite-difference checker for the tests of analytic derivatives: central
// differences of a scalar function (gradient) or of a vector function (Jacobian,
// i.e. the Hessian when the function is a gradient), compared with a relative and
// absolute tolerance. Every spring derivative of the optimiser is checked with it.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <sstream>

namespace hyperspring::testing {

/// Central-difference gradient of f: Rⁿ → R at x with step h (error O(h²)).
template <class F>
Eigen::VectorXd fd_gradient(F&& f, const Eigen::VectorXd& x, double h = 1e-6) {
  Eigen::VectorXd g(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    Eigen::VectorXd xp = x, xm = x;
    xp[i] += h;
    xm[i] -= h;
    g[i] = (f(xp) - f(xm)) / (2.0 * h);
  }
  return g;
}

/// Central-difference Jacobian of g: Rⁿ → Rᵐ at x (row j: ∂g_j/∂x).
template <class G>
Eigen::MatrixXd fd_jacobian(G&& g, const Eigen::VectorXd& x, double h = 1e-6) {
  const Eigen::VectorXd g0 = g(x);
  Eigen::MatrixXd J(g0.size(), x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    Eigen::VectorXd xp = x, xm = x;
    xp[i] += h;
    xm[i] -= h;
    J.col(i) = (g(xp) - g(xm)) / (2.0 * h);
  }
  return J;
}

/// Success when |analytic − numeric| ≤ atol + rtol·|numeric| entry by entry.
inline ::testing::AssertionResult near_fd(const Eigen::MatrixXd& analytic, const Eigen::MatrixXd& numeric,
                                          double rtol = 1e-6, double atol = 1e-7) {
  if (analytic.rows() != numeric.rows() || analytic.cols() != numeric.cols())
    return ::testing::AssertionFailure() << "shape " << analytic.rows() << "×" << analytic.cols() << " vs "
                                         << numeric.rows() << "×" << numeric.cols();
  for (Eigen::Index i = 0; i < analytic.rows(); ++i)
    for (Eigen::Index j = 0; j < analytic.cols(); ++j) {
      const double a = analytic(i, j), n = numeric(i, j);
      if (!(std::abs(a - n) <= atol + rtol * std::abs(n))) {
        std::ostringstream os;
        os << "entry (" << i << ", " << j << "): analytic " << a << ", finite difference " << n << "\nanalytic:\n"
           << analytic << "\nfinite difference:\n"
           << numeric;
        return ::testing::AssertionFailure() << os.str();
      }
    }
  return ::testing::AssertionSuccess();
}

}  // namespace hyperspring::testing
