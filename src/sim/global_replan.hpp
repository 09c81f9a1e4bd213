// Private: global replanning in the closed loop (docs/planner.md, "Global replanning"). The
// sensed occupancy is the prior map plus every cell a scan has hit that the prior map does not
// explain, each such cell a disc over the cell (half its diagonal, plus twice the range noise);
// the carried system is planned on it in SE(2) (plan_se2: object rectangle and both robot discs,
// motions certified) from the believed object pose to the goal.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_set>
#include <vector>

#include "hyperspring/geometry/obstacles.hpp"
#include "hyperspring/planning/occupancy_grid.hpp"
#include "hyperspring/sim/laser_scan.hpp"
#include "hyperspring/sim/scene.hpp"
#include "hyperspring/types.hpp"

namespace hyperspring::detail {

/// The prior map and the unexplained cells the scans hit, in the believed frame.
class SensedMap {
 public:
  explicit SensedMap(const Scene& scene);
  /// Adds the returns of `scan`, placed with its believed pose.
  void add(const LaserScan& scan);
  /// The prior map's exact obstacles and one disc per unexplained hit cell.
  Obstacles obstacles() const;
  /// Unexplained hit cells so far.
  std::size_t cells() const { return discs_.size(); }

 private:
  bool explained(const Vector2d& q) const;

  GlobalReplanSettings settings_;
  Workspace workspace_;
  Obstacles prior_;
  OccupancyGrid explained_;  // the prior map rasterised and inflated by settings.explained
  double radius_ = 0.0;      // disc radius of a hit cell [m]
  std::unordered_set<std::int64_t> seen_;
  std::vector<Circle> discs_;
};

/// One global replan's outcome.
struct GlobalPlan {
  bool solved = false;
  bool blocked = false;       ///< unsolved because no way exists in what was sensed (or none within the budget)
  std::string reason;         ///< why not solved
  PreplannedPath path;        ///< the new path (object poses, P, Q, θ) when solved
  std::int64_t iterations = 0;  ///< planner iterations used
  double seconds = 0.0;       ///< wall time of the plan [s]
};

/// Plans the carried system from `start` to the scene's goal on `sensed` (attempt: mixes the seed).
GlobalPlan plan_globally(const Scene& scene, const Obstacles& sensed, const Pose2& start, int attempt);

/// Throws std::invalid_argument naming the first bad `replanning.*` field.
void validate_replanning(const Scene& scene);

}  // namespace hyperspring::detail
