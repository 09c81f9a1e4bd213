// Obstacle model "hyperelliptic" (see the header) and its driver instance: the
// kernel inlines into this TU's loops.
#include "method/models/hyperelliptic.hpp"

#include <cmath>

namespace hyperspring::detail {

namespace {
// A point outside the (slightly padded) cut-off rectangle is one the kernel rejects
// by its bound max(|x|/a, |y|/b) > 1 + d_min: the cull skips it with two comparisons.
CullBox cull_box(double reach_x, double reach_y) { return {reach_x * (1.0 + 1e-9), reach_y * (1.0 + 1e-9)}; }
}  // namespace

HyperellipticModel::HyperellipticModel(const ModelInputs& in)
    : kernel_(kernel_of(in.potential)),
      s1_(in.potential.s1()),
      reach_x_((1.0 + in.potential.d_min()) * in.potential.a()),
      reach_y_((1.0 + in.potential.d_min()) * in.potential.b()),
      total_(in.obstacles.rows()),
      box_(cull_box(reach_x_, reach_y_)),
      // Cell size: half of the query's short half-size; smaller cells visit fewer
      // points outside it at a small cost per cell. The result does not depend on it:
      // pushes are summed in input order. The queries reach hypot(reach_x, reach_y)
      // from the centre, |s1| from P_i.
      grid_(reachable_obstacle_grid(in.obstacles, in.P, in.settings.max_step, in.settings.iterations,
                                    std::abs(s1_) + std::hypot(reach_x_, reach_y_), 0.5 * reach_y_)),
      hits_(grid_.size()),
      lists_(static_cast<std::size_t>(in.P.rows()), box_, 0.5 * in.settings.max_step, 0.5 * in.settings.max_step),
      acc_(kernel_) {}

NetRepulsion HyperellipticModel::query(const Vector2d& P, const Vector2d& e, bool need_distance) {
  const Vector2d c = centre_from_support(P, e, s1_);
  hits_.clear();
  grid_.for_each_in_rectangle(c, e, reach_x_, reach_y_, [&](const Vector2d& o, int index) {
    const Vector2d local = to_local(o, c, e);
    if (box_.inside(local)) hits_.push_back({index, local.x(), local.y()});
  });
  hits_.sort_by_index();
  acc_.reset();
  if (need_distance) {
    for (const Hit& h : hits_) acc_.add_local(Vector2d(h.x, h.y), false);
  } else {
    for (const Hit& h : hits_) acc_.add_local_push_only(Vector2d(h.x, h.y));
  }
  return acc_.finish(e, total_);
}

bool HyperellipticModel::rebuild(std::size_t i, const Vector2d& c, const Vector2d& e) {
  const double mx = lists_.margin_x(), my = lists_.margin_y();
  hits_.clear();
  grid_.for_each_in_rectangle(c, e, reach_x_ + mx, reach_y_ + my, [&](const Vector2d& o, int index) {
    if (box_.inside(to_local(o, c, e), mx, my)) hits_.push_back({index, o.x(), o.y()});
  });
  hits_.sort_by_index();
  return lists_.rebuild(i, hits_, grid_.size(), c, e);
}

PoseDiagnostics HyperellipticModel::diagnose(Eigen::Index i, const Vector2d& P, const Vector2d& e) {
  const Vector2d c = centre_from_support(P, e, s1_);
  const std::size_t li = static_cast<std::size_t>(i);
  NetRepulsion r;
  if (!lists_.covers(li, c, e)) {
    r = query(P, e, true);
  } else {
    acc_.reset();
    lists_.for_each_listed(li, c, e, [&](const Vector2d& local) { acc_.add_local(local, false); });
    r = acc_.finish(e, total_);
  }
  return {r.force, r.active, r.min_distance};
}

OptimizerResult run_hyperelliptic(const OptimizeCall& call) { return run_driver<HyperellipticModel>(call); }

}  // namespace hyperspring::detail
