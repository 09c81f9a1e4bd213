// Time per laser beam of the Box2D adapter's cast (Box2dWorld::ray_cast: the static-fixture index,
// Box2D's tree walk for ties and grazing beams) against Box2D's tree walk alone (ray_cast_tree),
// on the shipped scenes' true obstacles, from both robots' poses along the preplanned path, full
// turns of the scene's beams. The two alternate round by round; every beam's answers must be equal
// (the count of differences is printed and must be 0).
//
//   build/cpp/benchmarks/laser_cast_timer [ROUNDS=5] [SCENES_DIR=scenarios]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "hyperspring/io/scenario.hpp"
#include "sim/box2d_world.hpp"

using namespace hyperspring;

namespace {

struct Beams {
  std::vector<Vector2d> origin, direction;
  double range = 4.0;
};

Beams beams_of(const Scene& s) {
  const PreplannedPath pre = s.preplanned_path();
  Beams b;
  b.range = s.laser.range_max;
  for (Eigen::Index i = 0; i < pre.P.rows(); ++i)
    for (const RowMatrixX2d* robot : {&pre.P, &pre.Q})
      for (int k = 0; k < s.laser.beams; ++k) {
        const double a = pre.theta[i] + s.laser.angle_min + k * s.laser.angle_increment;
        b.origin.push_back(robot->row(i).transpose());
        b.direction.emplace_back(std::cos(a), std::sin(a));
      }
  return b;
}

template <class Cast>
double time_ns(const Beams& b, std::vector<double>* out, Cast&& cast) {
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < b.origin.size(); ++i) (*out)[i] = cast(b.origin[i], b.direction[i], b.range);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return 1e9 * s / static_cast<double>(b.origin.size());
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const int rounds = argc > 1 ? std::atoi(argv[1]) : 5;
  const std::string dir = argc > 2 ? argv[2] : "scenarios";
  if (rounds < 1) {
    std::fprintf(stderr, "laser_cast_timer: ROUNDS must be >= 1, got %s\n", argv[1]);
    return 2;
  }
  std::printf("| scene | obstacles | beams | tree walk [ns/beam] | index [ns/beam] | speed-up | left to the tree | differences |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const char* name : {"paper", "doorway", "depot", "corridor_turn", "slalom"}) {
    const io::Scenario sc = io::load_scenario(dir + "/" + name + ".yaml");
    const Scene s = sc.build_scene("adaptive", false, sc.waypoints(), true);
    detail::WorldConfig cfg;
    cfg.obstacles = s.true_obstacles();
    cfg.object_pose = s.start;
    const detail::Box2dWorld world(cfg);
    const Beams b = beams_of(s);
    std::vector<double> fast(b.origin.size()), tree(b.origin.size());
    std::vector<double> t_fast, t_tree;
    for (int r = 0; r < rounds; ++r) {
      t_tree.push_back(time_ns(b, &tree, [&](const Vector2d& o, const Vector2d& d, double m) { return world.ray_cast_tree(o, d, m); }));
      t_fast.push_back(time_ns(b, &fast, [&](const Vector2d& o, const Vector2d& d, double m) { return world.ray_cast(o, d, m); }));
    }
    long differ = 0;
    for (std::size_t i = 0; i < fast.size(); ++i) differ += !(fast[i] == tree[i] || (std::isinf(fast[i]) && std::isinf(tree[i])));
    const std::array<std::size_t, 2> c = world.ray_cast_counts();
    char left[64] = "all (few fixtures)";
    if (c[0] + c[1] > 0)
      std::snprintf(left, sizeof left, "%.2f %%", 100.0 * static_cast<double>(c[1]) / static_cast<double>(c[0] + c[1]));
    std::printf("| %s | %zu | %zu | %.0f | %.0f | %.2f | %s | %ld |\n", name,
                cfg.obstacles.polygons.size() + cfg.obstacles.circles.size(), b.origin.size(), median(t_tree),
                median(t_fast), median(t_tree) / median(t_fast), left, differ);
  }
  return 0;
}
