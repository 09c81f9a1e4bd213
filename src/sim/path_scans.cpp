// Laser scans along a path, through the simulator's own lasers (sim/laser_sensor.hpp).
#include "hyperspring/sim/path_scans.hpp"

#include <cmath>
#include <string>
#include <unordered_set>

#include "common/validation.hpp"
#include "hyperspring/formation.hpp"
#include "sim/box2d_world.hpp"
#include "sim/laser_sensor.hpp"

namespace hyperspring {

RowMatrixX2d sensed_points_along(const Scene& scene, const PoseMatrix& object_poses, std::uint64_t seed,
                                 double spacing) {
  scene.validate();
  if (object_poses.rows() < 1 || !object_poses.allFinite())
    throw_invalid("object_poses must be N x 3 finite poses with N >= 1, got " + std::to_string(object_poses.rows()) +
                  " rows");
  require_non_negative("spacing", spacing);
  detail::WorldConfig wc;
  wc.obstacles = scene.true_obstacles();
  wc.object_length = scene.object.length;
  wc.object_width = scene.object.width;
  wc.s1 = scene.object.s1;
  wc.s2 = scene.object.s2;
  wc.robot_radius = scene.robot.radius;
  wc.object_pose = object_poses.row(0).transpose();
  const detail::Box2dWorld world(wc);  // only its laser world is used: the bodies never move
  detail::LaserSensor laser(scene.laser, seed);
  std::unordered_set<std::int64_t> cells;
  std::vector<Vector2d> out;
  const double supports[2] = {scene.object.s1, scene.object.s2};
  for (Eigen::Index i = 0; i < object_poses.rows(); ++i) {
    const Pose2 pose = object_poses.row(i).transpose();
    for (int r = 0; r < 2; ++r) {
      Pose2 sensor;
      sensor << support_position(pose, supports[r]), pose.z();
      const LaserScan scan = laser.scan(world, r, 0.0, sensor, sensor);
      const RowMatrixX2d pts = scan.points_world(sensor);
      for (Eigen::Index k = 0; k < pts.rows(); ++k) {
        const Vector2d q = pts.row(k).transpose();
        if (spacing > 0.0) {
          const auto cx = static_cast<std::int64_t>(std::floor(q.x() / spacing));
          const auto cy = static_cast<std::int64_t>(std::floor(q.y() / spacing));
          const std::int64_t key = static_cast<std::int64_t>((static_cast<std::uint64_t>(cx) << 32) ^
                                                             (static_cast<std::uint64_t>(cy) & 0xffffffffull));
          if (!cells.insert(key).second) continue;
        }
        out.push_back(q);
      }
    }
  }
  RowMatrixX2d m(static_cast<Eigen::Index>(out.size()), 2);
  for (std::size_t k = 0; k < out.size(); ++k) m.row(static_cast<Eigen::Index>(k)) = out[k].transpose();
  return m;
}

}  // namespace hyperspring
