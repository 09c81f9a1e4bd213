// SpringPathOptimizer: checks the inputs, then dispatches once per call to the
// driver instance of the selected obstacle model (model_registry.cpp). The parts:
// spring_terms.hpp (Eqs. 6, 7, 9 derivatives), angular_step.hpp (θ and push steps),
// candidate_lists.hpp (obstacle grid, hit buffer, candidate lists), path_state.hpp,
// optimizer_driver.hpp (the loop) and models/ (one file per obstacle model).
#include "hyperspring/method/spring_path_optimizer.hpp"

#include <cmath>
#include <string>

#include "common/validation.hpp"
#include "method/model_registry.hpp"
#include "method/settings_validation.hpp"

namespace hyperspring {

void detail::validate_optimizer(const OptimizerSettings& s, const KeyPaths& keys) {
  require_positive(keys("k").c_str(), s.k);
  if (s.iterations < 1 || s.iterations > kMaxOptimizerIterations)
    throw_invalid(keys("iterations") + " must be in [1, " + std::to_string(kMaxOptimizerIterations) + "], got " +
                  std::to_string(s.iterations));
  require_positive(keys("levenberg").c_str(), s.levenberg);
  require_positive(keys("max_step").c_str(), s.max_step);
  require_positive(keys("max_dtheta").c_str(), s.max_dtheta);
  require_non_negative(keys("tolerance").c_str(), s.tolerance);
  // Every registered model's own settings: they are all fields of one struct, so a
  // settings object stays valid when only its model is switched.
  for (const detail::ModelEntry& m : detail::model_registry().entries()) m.validate(s, keys);
  const detail::ModelEntry& selected = detail::selected_model(s);
  for (const auto& [key, value] : s.model_parameters) {
    bool known = false;
    for (const std::string& name : selected.parameters) known = known || name == key;
    if (!known) {
      std::string names;
      for (const std::string& name : selected.parameters) names += (names.empty() ? "" : ", ") + name;
      throw_invalid(keys("model_parameters") + ": '" + key + "' is not a parameter of model " + selected.name +
                    (names.empty() ? " (it takes none)" : " (it takes " + names + ")"));
    }
    require_finite((keys("model_parameters") + "['" + key + "']").c_str(), value);
  }
}

void validate(const OptimizerSettings& s) { detail::validate_optimizer(s, KeyPaths{}); }

SpringPathOptimizer::SpringPathOptimizer(const HyperellipticPotential& potential, const OptimizerSettings& settings)
    : potential_(potential), settings_(settings) {
  validate(settings_);
}

namespace {

void check_path(const PointsRef& P, const Eigen::Ref<const VectorXd>& theta, const PointsRef& obstacles) {
  const Eigen::Index N = P.rows();
  if (N < 2) throw_invalid("P must be N×2 with N >= 2, got " + std::to_string(N) + "×2");
  if (theta.size() != N)
    throw_invalid("theta must have one entry per pathway point (" + std::to_string(N) + "), got " +
                  std::to_string(theta.size()));
  require_finite_points("P", P);
  require_finite_vector("theta", theta);
  // Vectorised check first; the row-by-row one names the bad row (same message).
  if (!obstacles.allFinite()) require_finite_points("obstacles", obstacles);
  for (Eigen::Index i = 0; i + 1 < N; ++i)
    if (std::abs(theta[i + 1] - theta[i]) > kPi)
      throw_invalid("theta must be continuous (|θ[i+1] − θ[i]| ≤ π; use unwrap_angles), got a jump of " +
                    format_value(theta[i + 1] - theta[i]) + " rad at index " + std::to_string(i));
}

void check_rest(const std::optional<VectorXd>& r, Eigen::Index N, const char* name) {
  if (!r) return;
  if (r->size() != N - 1)
    throw_invalid(std::string(name) + " must have N − 1 = " + std::to_string(N - 1) + " entries, got " +
                  std::to_string(r->size()));
  for (Eigen::Index j = 0; j < r->size(); ++j)
    if (!std::isfinite((*r)[j]) || (*r)[j] < 0.0)
      throw_invalid(std::string(name) + " must be finite and >= 0, got " + format_value((*r)[j]) + " at index " +
                    std::to_string(j));
}

}  // namespace

OptimizerResult SpringPathOptimizer::optimize(const PointsRef& P, const Eigen::Ref<const VectorXd>& theta,
                                              const PointsRef& obstacles, const std::optional<VectorXd>& rest_p,
                                              const std::optional<VectorXd>& rest_q) const {
  check_path(P, theta, obstacles);
  check_rest(rest_p, P.rows(), "rest_lengths_p");
  check_rest(rest_q, P.rows(), "rest_lengths_q");
  const detail::OptimizeCall call{potential_, settings_, P, theta, obstacles, rest_p, rest_q};
  return detail::selected_model(settings_).run(call);
}

}  // namespace hyperspring
