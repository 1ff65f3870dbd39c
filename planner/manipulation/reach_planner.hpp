#pragma once

// Reaching in the manipulation domain: IK over the URDF chains, grasps and releases planned as
// approach / target / retreat configurations, whether an arm reaches a place from where the
// base stands (cached, since conditions ask every tick), what execution refuted, and the
// joint-space paths between configurations. Its own owner so that a planner of arm motion asks
// `RobotChecker` for validity and knows nothing of routes beyond the one it reads.

#include <cstddef>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "planner/manipulation/domain_params.hpp"
#include "planner/manipulation/places.hpp"
#include "planner/manipulation/planning_meter.hpp"
#include "planner/manipulation/query_seeds.hpp"
#include "planner/manipulation/robot_checker.hpp"
#include "planner/manipulation/route_book.hpp"
#include "world/collision_scene.hpp"
#include "world/pose.hpp"
#include "world/simulation.hpp"

namespace pabt::planner::manipulation {

/// Which grasps an arm action may use.
enum class GraspFamily { TopDown, Side, Any };

/// An arm configuration that reaches a target, with the pre-target configuration the arm comes
/// from (backed off along the approach) and after it (lifted).
struct ReachPlan {
  std::size_t arm = 0;
  std::vector<double> q_approach;  ///< backed off along the approach direction
  std::vector<double> q_target;
  std::vector<double> q_retreat;  ///< lifted straight up from the target
};

/// The frame of an object as it rests: a box that has tipped over onto another face is the
/// same box standing upright with its sizes permuted (the body axis that points most nearly
/// up becomes z); a ball is looked at along the world axes. Grasps are planned in this frame,
/// so an object that fell is grasped as readily as one that was set down.
std::pair<world::Shape, Eigen::Isometry3d> resting_frame(const world::Shape& shape,
                                                         const Eigen::Isometry3d& pose);

/// Plans how the arms reach places. Single threaded.
class ReachPlanner {
 public:
  ReachPlanner(world::Simulation& sim, const DomainParams& params, const PlaceRegistry& places,
               RobotChecker& checker, PlanningMeter& meter, QuerySeeds& seeds,
               const RouteBook& routes);

  /// IK: joints with which `arm`, on a base at `base`, puts the TCP at `position` with its
  /// approach axis along `approach` (unit, world frame). Warm-started from `seed_q`.
  std::optional<std::vector<double>> solve_ik(std::size_t arm, const world::Pose2& base,
                                              const Eigen::Vector3d& position,
                                              const Eigen::Vector3d& approach,
                                              std::span<const double> seed_q);
  /// True when no joint positions of `arm`, on a base at `base`, bring its TCP within `slack`
  /// of `point`: the point lies outside the arm's workspace ball (`world::ArmModel`). Lets a
  /// reach query that must fail skip IK, which is dearest when it fails (every candidate
  /// grasp, three solves each, every restart) and which conditions ask every tick as the base
  /// drives up to a place.
  bool beyond_reach(std::size_t arm, const world::Pose2& base, const Eigen::Vector3d& point,
                    double slack) const;
  /// A grasp of `object` by `arm` from base pose `base`: the first grasp candidate whose
  /// approach, grasp and lift configurations IK reaches and the FCL scene finds free.
  std::optional<ReachPlan> plan_grasp(std::size_t arm, std::string_view object,
                                      const world::Pose2& base,
                                      GraspFamily family = GraspFamily::Any, std::size_t skip = 0);
  /// Putting the object held by `arm` down with its centre at `centre`, from `base`.
  std::optional<ReachPlan> plan_release(std::size_t arm, const Eigen::Vector3d& centre,
                                        const world::Pose2& base);
  /// Whether `arm` (not broken) reaches `place` from the base's current pose: a grasp for an
  /// object (of every grasp family while a route bound for that is driven: see
  /// `Route::every_grasp_family_arm`), a release at a placement, a release above a region's
  /// centre. Cached per base pose and target, since conditions ask every tick.
  bool reachable(std::string_view arm, std::string_view place);
  /// An attempt to reach `place` with `arm` from the base's current pose failed in execution
  /// (no grasp found, the motion hit something). After `kFailuresRefutingReach` such failures
  /// from one pose — each grasp family once — `reachable` is false there: the test was too
  /// optimistic, and the tree's `MoveTo` then finds another base pose (HBF's geometric
  /// feedback) instead of the same attempt being repeated from the same spot.
  void note_failed_reach(std::string_view arm, std::string_view place);
  static constexpr int kFailuresRefutingReach = 2;
  /// A search for a spot to put `object` down found none from the base's current pose, nor a
  /// short drive away. After `kFailuresRefutingPutDown` such searches from one pose,
  /// `put_down_refuted_here` is true there, and PutDown fails at once instead of searching
  /// again: each search tries hundreds of spots with IK, and the tree retries PutDown every
  /// tick while it has attempts left (a run in a narrow doorway spent 100 s of CPU on it).
  void note_failed_put_down(std::string_view object);
  bool put_down_refuted_here(std::string_view object) const;
  static constexpr int kFailuresRefutingPutDown = 2;

  /// Joint-space path from `from` to `to` for `arm` at the current base: the straight line
  /// when it is free, else an OMPL plan; empty when neither works, with `why_not` saying
  /// what is in the way.
  std::vector<std::vector<double>> arm_path(std::size_t arm, std::span<const double> from,
                                            std::span<const double> to,
                                            const world::IgnoreSet& ignore,
                                            std::string* why_not = nullptr);

 private:
  /// A route bound to `place` for every grasp family of `arm`, to an object that has not moved
  /// since.
  bool bound_for_every_grasp_family(std::size_t arm, std::string_view place,
                                    const Eigen::Vector3d& point) const;
  struct ReachCacheEntry {
    world::Pose2 base;
    Eigen::Vector3d target;
    bool reachable = false;
    std::vector<Eigen::Vector3d> movers;  ///< where the movers were (`mover_positions`)
  };

  world::Simulation& sim_;
  const DomainParams& params_;
  const PlaceRegistry& places_;
  RobotChecker& checker_;
  PlanningMeter& meter_;
  QuerySeeds& query_seeds_;
  const RouteBook& routes_;
  std::map<std::string, ReachCacheEntry, std::less<>> reach_cache_;
  // Failures in execution counted per base pose they happened at: reaches ("arm|place") and
  // put-down searches ("put-down|object"). Driving elsewhere starts the count afresh.
  struct PoseFailures {
    world::Pose2 base;
    int count = 0;
  };
  void note_failure_here(const std::string& key);
  int failures_here(std::string_view key) const;
  std::map<std::string, std::vector<PoseFailures>, std::less<>> failures_by_pose_;
};

}  // namespace pabt::planner::manipulation
