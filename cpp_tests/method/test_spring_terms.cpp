// The spring terms (src/method/spring_terms.hpp, angular_step.hpp) against finite
// differences: add_spring's gradient and (safeguarded) Hessian, add_angular_spring's
// U'(θ) and U''(θ) with the hand-derived d²l/dθ², and the two Newton steps.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fd_checker.hpp"
#include "method/angular_step.hpp"
#include "method/spring_terms.hpp"

using namespace hyperspring;
using namespace hyperspring::detail;
using hyperspring::testing::fd_gradient;
using hyperspring::testing::fd_jacobian;
using hyperspring::testing::near_fd;

namespace {

Vector2d v2(const Eigen::VectorXd& x) { return Vector2d(x[0], x[1]); }
Vector2d e_of(double th) { return Vector2d(std::cos(th), std::sin(th)); }

struct Spring {
  double k, l0;
  Vector2d X, R;
};

Spring random_spring(std::mt19937& rng, bool stretched) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Spring s{0.5 + 3.0 * std::abs(u(rng)), 0.0, Vector2d(u(rng), u(rng)), Vector2d(u(rng), u(rng))};
  const double l = (s.X - s.R).norm();
  s.l0 = stretched ? l * (0.2 + 0.7 * std::abs(u(rng))) : l * (1.1 + std::abs(u(rng)));
  return s;
}

}  // namespace

TEST(SpringTerms, AddSpringGradientIsTheEnergysDerivative) {
  std::mt19937 rng(1);
  for (int c = 0; c < 200; ++c) {
    const Spring s = random_spring(rng, c % 2 == 0);
    Vector2d g = Vector2d::Zero();
    Matrix2d H = Matrix2d::Zero();
    add_spring(s.k, s.X, s.R, s.l0, &g, &H);
    const auto U = [&](const Eigen::VectorXd& x) { return spring_energy(s.k, v2(x), s.R, s.l0); };
    EXPECT_TRUE(near_fd(g, fd_gradient(U, s.X))) << "case " << c;
  }
}

TEST(SpringTerms, AddSpringHessianIsExactWhereStretchedAndClippedWhereCompressed) {
  std::mt19937 rng(2);
  for (int c = 0; c < 200; ++c) {
    const bool stretched = c % 2 == 0;
    const Spring s = random_spring(rng, stretched);
    Vector2d g = Vector2d::Zero();
    Matrix2d H = Matrix2d::Zero();
    add_spring(s.k, s.X, s.R, s.l0, &g, &H);
    const auto grad = [&](const Eigen::VectorXd& x) {
      Vector2d gx = Vector2d::Zero();
      Matrix2d Hx = Matrix2d::Zero();
      add_spring(s.k, v2(x), s.R, s.l0, &gx, &Hx);
      return Eigen::VectorXd(gx);
    };
    const Eigen::MatrixXd exact = fd_jacobian(grad, s.X);
    if (stretched) {
      EXPECT_TRUE(near_fd(H, exact, 1e-5, 1e-6)) << "case " << c;
    } else {
      // Compressed: the exact Hessian's negative transverse term k(1 − l0/l)(I − uuᵀ) is dropped.
      const Vector2d diff = s.X - s.R;
      const double l = diff.norm();
      const Vector2d u = diff / l;
      const Matrix2d dropped = s.k * (1.0 - s.l0 / l) * (Matrix2d::Identity() - u * u.transpose());
      EXPECT_TRUE(near_fd(H + dropped, exact, 1e-5, 1e-6)) << "case " << c;
      // Positive semi-definite (a symmetric 2×2 matrix: trace and determinant ≥ 0).
      EXPECT_NEAR(H(0, 1), H(1, 0), 1e-15);
      EXPECT_GE(H.trace(), 0.0);
      EXPECT_GE(H(0, 0) * H(1, 1) - H(0, 1) * H(1, 0), -1e-12);
    }
  }
}

TEST(SpringTerms, AddSpringAtCoincidentPointsIsIsotropicStiffness) {
  Vector2d g = Vector2d::Zero();
  Matrix2d H = Matrix2d::Zero();
  add_spring(2.0, Vector2d(1, 1), Vector2d(1, 1), 0.3, &g, &H);
  EXPECT_EQ(g, Vector2d::Zero());
  EXPECT_EQ(H, 2.0 * Matrix2d::Identity());
}

TEST(SpringTerms, AngularSpringDerivativesMatchFiniteDifferences) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int c = 0; c < 300; ++c) {
    const double k = 0.5 + 3.0 * std::abs(u(rng)), C = 0.3 + 2.0 * std::abs(u(rng));
    const Vector2d P(u(rng), u(rng)), R(2 * u(rng), 2 * u(rng));
    const double th = 3.0 * u(rng);
    const double l = (P + C * e_of(th) - R).norm();
    const double l0 = l * (0.3 + 1.4 * std::abs(u(rng)));  // stretched and compressed
    if (l < 1e-3) continue;
    double d1 = 0.0, d2 = 0.0;
    add_angular_spring(k, C, P, e_of(th), R, l0, &d1, &d2);
    const auto U = [&](const Eigen::VectorXd& t) { return spring_energy(k, P + C * e_of(t[0]), R, l0); };
    const auto dU = [&](const Eigen::VectorXd& t) {
      double a = 0.0, b = 0.0;
      add_angular_spring(k, C, P, e_of(t[0]), R, l0, &a, &b);
      return Eigen::VectorXd::Constant(1, a);
    };
    const Eigen::VectorXd t0 = Eigen::VectorXd::Constant(1, th);
    EXPECT_TRUE(near_fd(Eigen::MatrixXd::Constant(1, 1, d1), fd_gradient(U, t0))) << "case " << c;
    EXPECT_TRUE(near_fd(Eigen::MatrixXd::Constant(1, 1, d2), fd_jacobian(dU, t0), 1e-5, 1e-6)) << "case " << c;
  }
}

TEST(SpringTerms, AngularSecondDerivativeOfLengthIsHandDerivedCorrectly) {
  // With l0 = 0, U = ½kl² and U'' = k(l'² + l·l''): l'' is isolated by subtracting
  // the l'² part, and checked against the second difference of l(θ) itself.
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int c = 0; c < 100; ++c) {
    const double C = 0.3 + 2.0 * std::abs(u(rng));
    const Vector2d P(u(rng), u(rng)), R(2 * u(rng), 2 * u(rng));
    const double th = 3.0 * u(rng);
    const auto len = [&](double t) { return (P + C * e_of(t) - R).norm(); };
    if (len(th) < 1e-2) continue;
    double d1 = 0.0, d2 = 0.0;
    add_angular_spring(1.0, C, P, e_of(th), R, 0.0, &d1, &d2);
    const double l = len(th), ldot = d1 / l, lddot = (d2 - ldot * ldot) / l;
    const double h = 1e-4;
    const double fd_ldot = (len(th + h) - len(th - h)) / (2 * h);
    const double fd_lddot = (len(th + h) - 2 * l + len(th - h)) / (h * h);
    EXPECT_NEAR(ldot, fd_ldot, 1e-7 * (1 + std::abs(fd_ldot))) << "case " << c;
    EXPECT_NEAR(lddot, fd_lddot, 1e-5 * (1 + std::abs(fd_lddot))) << "case " << c;
  }
}

TEST(SpringTerms, SpringStepIsTheLevenbergNewtonStepAndBounded) {
  const Vector2d Pm(0, 0), Pp(2, 0.2), P0(1.0, 0.3);
  const double k = 3.0, lambda = 3e-3;
  Vector2d g = Vector2d::Zero();
  Matrix2d H = lambda * Matrix2d::Identity();
  add_spring(k, P0, Pm, 0.9, &g, &H);
  add_spring(k, P0, Pp, 1.1, &g, &H);
  const Vector2d dP = spring_step(k, lambda, 10.0, P0, Pm, 0.9, Pp, 1.1);
  EXPECT_TRUE(near_fd(H * dP, -g, 1e-12, 1e-14));
  const Vector2d bounded = spring_step(k, lambda, 1e-3, P0, Pm, 0.9, Pp, 1.1);
  EXPECT_NEAR(bounded.norm(), 1e-3, 1e-15);
  EXPECT_NEAR(bounded.normalized().dot(dP.normalized()), 1.0, 1e-12);
}

TEST(AngularStep, NewtonWhereConvexGradientElseAndBounded) {
  StepLimits s;
  s.k = 3.0;
  s.C = 1.5;
  s.lambda = 3e-3;
  s.max_dtheta = 10.0;
  const Vector2d P(0, 0), Qm(-1, 1.6), Qp(1.2, 1.4);
  const Vector2d e0 = e_of(1.4);
  double d1 = 0.0, d2 = 0.0;
  add_angular_spring(s.k, s.C, P, e0, Qm, 1.0, &d1, &d2);
  add_angular_spring(s.k, s.C, P, e0, Qp, 1.0, &d1, &d2);
  ASSERT_GT(d2, s.lambda * s.C * s.C);
  EXPECT_DOUBLE_EQ(theta_step(s, P, e0, Qm, 1.0, Qp, 1.0), -d1 / d2);
  s.max_dtheta = 1e-4;
  EXPECT_LE(std::abs(theta_step(s, P, e0, Qm, 1.0, Qp, 1.0)), 1e-4);
}

TEST(AngularStep, ApplyPushBoundsRobotOnesShareAndTurnsAlongTheTangent) {
  StepLimits s;
  s.C = 2.0;
  s.max_step = 0.05;
  s.max_dtheta = 0.1;
  Vector2d P(1, 1);
  double th = 0.0;
  apply_push(s, Vector2d(1.0, 0.0), Vector2d(0.0, 0.02), e_of(0.0), &P, &th);
  EXPECT_DOUBLE_EQ(P.x(), 1.05);  // |f1| bounded by max_step
  EXPECT_DOUBLE_EQ(th, 0.01);     // f2·t/C with t = (0, 1)
}
