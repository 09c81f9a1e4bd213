// Bindings for SpringPathOptimizer, its settings and result.
#include "common.hpp"
#include "cancellation.hpp"
#include "hyperspring/method/spring_path_optimizer.hpp"
#include "method/model_registry.hpp"
#include "named_choice.hpp"

namespace hyperspring::bindings {

namespace {

ChoiceValue<ObstacleModel> model_value(const OptimizerSettings& s) { return choice_value(s.model, detail::model_registry()); }
void set_model(OptimizerSettings& s, const ChoiceValue<ObstacleModel>& value) {
  s.model = choice_from<ObstacleModel>(value, detail::model_registry(), "model");
}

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
      .def_readwrite("k", &OptimizerSettings::k)
      .def_readwrite("iterations", &OptimizerSettings::iterations)
      .def_readwrite("order", &OptimizerSettings::order)
      .def_property("model", &model_value, &set_model,
                    "the obstacle model: an ObstacleModel, or a registered name (str) for a plug-in")
      .def_readwrite("levenberg", &OptimizerSettings::levenberg)
      .def_readwrite("max_step", &OptimizerSettings::max_step)
      .def_readwrite("max_dtheta", &OptimizerSettings::max_dtheta)
      .def_readwrite("tolerance", &OptimizerSettings::tolerance)
      .def_readwrite("baseline_radius", &OptimizerSettings::baseline_radius)
      .def_readwrite("baseline_k", &OptimizerSettings::baseline_k)
      .def_property(
          "model_name", [](const OptimizerSettings& s) { return s.model.name(); },
          [](OptimizerSettings& s, const std::string& name) { set_model(s, name); },
          "the same selector as `model`, by registered name (obstacle_model_names())")
      .def_readwrite("model_parameters", &OptimizerSettings::model_parameters,
                     "coefficients of a plug-in model, by name (dict[str, float]); built-in models take none")
      .def_readwrite("adaptive", &OptimizerSettings::adaptive, "the adaptive method's settings (AdaptiveSettings)")
      .def("__repr__", [](const OptimizerSettings& s) {
        return fields_repr(s, "OptimizerSettings",
                           {"k", "iterations", "order", "model", "model_parameters", "levenberg",
                            "max_step", "max_dtheta", "tolerance", "baseline_radius", "baseline_k"});
      });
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
      .value("adaptive", ObstacleModel::adaptive, "issue 12: adapted coefficients, self-check, escalation");
  py::enum_<IterationOrder>(m, "IterationOrder", "How the Newton iterations are ordered over the pathway points.")
      .value("point_major", IterationOrder::point_major, "all iterations on point i, then point i + 1")
      .value("sweep_major", IterationOrder::sweep_major, "Gauss-Seidel sweeps over all interior points");

  py::class_<OptimizerSettings> settings(m, "OptimizerSettings", R"doc(
Settings of SpringPathOptimizer. Defaults are the paper's where it gives them.

Attributes
----------
k : float
    Spring constant (Eq. 6), > 0, non-dimensional (U = k/2 (l - l0)^2 in m^2). Paper: 3.
iterations : int
    Newton iterations per pathway point, >= 1. Paper: 30.
order : IterationOrder
    sweep_major (default) or point_major.
model : ObstacleModel
    hyperelliptic (default), compression_spring (baseline) or none.
levenberg : float
    Levenberg term relative to k added to the spring Hessian, > 0.
max_step : float
    Bound on |dP| of one update [m], > 0.
max_dtheta : float
    Bound on |dtheta| of one update [rad], > 0.
tolerance : float
    Converged when the largest move of a sweep is <= tolerance [m], >= 0.
baseline_radius, baseline_k : float
    The baseline's influence radius r0 [m] > 0 and spring constant k_c >= 0 (push = k_c (r0 - r) [m]).
)doc");
  bind_settings_fields(settings);

  py::class_<OptimizerResult>(m, "OptimizerResult", "Result of SpringPathOptimizer.optimize.")
      .def_readonly("P", &OptimizerResult::P, "(N, 2) robot 1's pathway points [m]")
      .def_readonly("Q", &OptimizerResult::Q, "(N, 2) robot 2's pathway points [m]")
      .def_readonly("theta", &OptimizerResult::theta, "(N,) object headings, continuous [rad]")
      .def_readonly("object_poses", &OptimizerResult::object_poses, "(N, 3) object centre (x, y) [m] and heading [rad]")
      .def_readonly("repulsion", &OptimizerResult::repulsion, "(N, 2) final normalised push per pose, world [m], as the model defines it (none: zero)")
      .def_readonly("min_distance", &OptimizerResult::min_distance, "(N,) smallest distance per final pose: d (hyperelliptic), r [m] (compression_spring), +inf (none)")
      .def_readonly("updates", &OptimizerResult::updates, "point updates made")
      .def_readonly("sweeps", &OptimizerResult::sweeps, "sweeps made")
      .def_readonly("spring_energy", &OptimizerResult::spring_energy, "final spring energy of P and Q [m^2]")
      .def_readonly("max_move_last_sweep", &OptimizerResult::max_move_last_sweep, "largest move in the last sweep [m]")
      .def_readonly("converged", &OptimizerResult::converged, "max_move_last_sweep <= tolerance")
      .def_readonly("active_points", &OptimizerResult::active_points, "most pushing points (springs for compression_spring, 0 for none) at one final pose")
      .def_readonly("smallest_distance", &OptimizerResult::smallest_distance, "min of min_distance")
      .def_readonly("attempts", &OptimizerResult::attempts, "adaptive: every attempt, in order (empty otherwise)")
      .def_readonly("certified_attempt", &OptimizerResult::certified_attempt,
                    "adaptive: index of the certified attempt returned, -1 if none certified")
      .def_readonly("returned_attempt", &OptimizerResult::returned_attempt,
                    "adaptive: index of the attempt returned (best clearance if none certified), -1 otherwise")
      .def_readonly("correction_seconds", &OptimizerResult::correction_seconds, "adaptive: wall time [s]")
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
