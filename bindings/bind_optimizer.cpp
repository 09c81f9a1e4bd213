// Bindings for SpringPathOptimizer, its settings and result.
#include "common.hpp"
#include "declared.hpp"
#include "method/method_fields.hpp"
#include "cancellation.hpp"
#include "hyperspring/method/spring_path_optimizer.hpp"

namespace hyperspring::bindings {

namespace {

std::optional<VectorXd> optional_vector(py::handle obj, const char* name) {
  if (obj.is_none()) return std::nullopt;
  auto a = to_vector(obj, name);
  return VectorXd(vector_view(a));
}

void bind_settings_fields(py::class_<OptimizerSettings>& cls) {
  cls
      .def(py::init([](const py::kwargs& kw) {
        OptimizerSettings s = from_kwargs<OptimizerSettings>(kw, "OptimizerSettings");
        validate(s);
        return s;
      }))
      .def("__repr__", [](const OptimizerSettings& s) { return declared_repr(s); });
  def_declared_fields(cls);
}

void bind_optimize_method(py::class_<SpringPathOptimizer>& cls) {
  cls
      .def(py::init<const HyperellipticPotential&, const OptimizerSettings&>(), py::arg("potential"),
           py::arg("settings") = OptimizerSettings())
      .def(
          "optimize",
          [](const SpringPathOptimizer& self, ArrayLike P, ArrayLike theta, OptionalArrayLike obstacles,
             OptionalArrayLike rest_lengths_p, OptionalArrayLike rest_lengths_q) {
            auto pa = to_points(P, "P");
            auto ta = to_vector(theta, "theta");
            CArray oa = obstacles.is_none() ? CArray(std::vector<py::ssize_t>{0, 2}) : to_points(obstacles, "obstacles");
            auto rp = optional_vector(rest_lengths_p, "rest_lengths_p");
            auto rq = optional_vector(rest_lengths_q, "rest_lengths_q");
            auto pv = points_view(pa);
            auto tv = vector_view(ta);
            auto ov = points_view(oa);
            return run_cancellable([&] { return self.optimize(pv, tv, ov, rp, rq); });
          },
          py::arg("P"), py::arg("theta"), py::arg("obstacles") = py::none(), py::kw_only(),
          py::arg("rest_lengths_p") = py::none(), py::arg("rest_lengths_q") = py::none(), R"doc(
Optimise robot 1's pathway points and the object headings against obstacle points.

Parameters
----------
P : (N, 2) float64 array
    Robot 1's preplanned pathway points [m], N >= 2. P[0] and P[-1] stay fixed.
theta : (N,) float64 array
    Object headings [rad], continuous; theta[0] and theta[-1] stay fixed.
obstacles : (M, 2) float64 array, optional
    Obstacle points in the world frame [m]; M may be 0.
rest_lengths_p, rest_lengths_q : (N - 1,) float64 arrays, optional
    Spring rest lengths of robot 1's and robot 2's segments [m]; default: those of the given path.

Returns
-------
OptimizerResult
)doc")
      .def_property_readonly("potential", &SpringPathOptimizer::potential)
      .def_property_readonly(
          "settings", [](const SpringPathOptimizer& self) { return OptimizerSettings(self.settings()); },
          "a copy of the validated settings (changing it does not change this optimiser)");
}

}  // namespace

void bind_optimizer(py::module_& m) {
  py::enum_<ObstacleModel>(m, "ObstacleModel", "What pushes the pathway points away from obstacle points.")
      .value("hyperelliptic", ObstacleModel::hyperelliptic, "the paper's hyperelliptic potential (Eqs. 1-5)")
      .value("compression_spring", ObstacleModel::compression_spring,
             "the baseline (Motoyashiki et al.): shape-blind compression springs on each robot point")
      .value("none", ObstacleModel::none, "springs only")
      .value("adaptive", ObstacleModel::adaptive, "adapted coefficients, self-check, escalation");
  bind_enum<IterationOrder>(m);

  py::class_<OptimizerSettings> settings(m, "OptimizerSettings", R"doc(
Settings of SpringPathOptimizer. Defaults are the paper's where it gives them (k = 3, 30
iterations); the model chooses the method, by registered name: hyperelliptic (default),
compression_spring (baseline), none, adaptive or a plug-in's (obstacle_model_names()); a
built-in may also be given as its ObstacleModel value.
)doc");
  bind_settings_fields(settings);

  py::class_<OptimizerResult> result(m, "OptimizerResult", "Result of SpringPathOptimizer.optimize.");
  def_declared_fields(result, false);
  result
      .def("__repr__", [](const OptimizerResult& r) {
        return "OptimizerResult(N=" + std::to_string(r.P.rows()) + ", updates=" + std::to_string(r.updates) +
               ", spring_energy=" + std::to_string(r.spring_energy) + ", max_move_last_sweep=" +
               std::to_string(r.max_move_last_sweep) + ", converged=" + (r.converged ? "True" : "False") +
               ", smallest_distance=" + std::to_string(r.smallest_distance) + ")";
      });

  py::class_<SpringPathOptimizer> optimizer(m, "SpringPathOptimizer", R"doc(
The paper's virtual-spring path optimiser (Eqs. 6-9) with the hyperelliptic push (Eqs. 1-5).

Parameters
----------
potential : HyperellipticPotential
    Fixes the object (L, H), the supports s1 < s2 (C = s2 - s1) and Eqs. 1-5.
settings : OptimizerSettings
)doc");
  bind_optimize_method(optimizer);
  m.def("obstacle_model_names", &obstacle_model_names,
        "Names of the registered obstacle models (src/method/model_registry.cpp), e.g. 'hyperelliptic'.");
}

}  // namespace hyperspring::bindings
