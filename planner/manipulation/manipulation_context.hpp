#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "planner/manipulation/domain_params.hpp"
#include "planner/manipulation/places.hpp"
#include "planner/manipulation/planning_meter.hpp"
#include "planner/manipulation/query_seeds.hpp"
#include "planner/manipulation/robot_checker.hpp"
#include "world/collision_scene.hpp"
#include "world/pose.hpp"
#include "world/simulation.hpp"

namespace pabt::planner::manipulation {

/// A base route to a place, planned when the subtree that drives there was built. `path_clear`
/// checks what is left of it; `MoveTo` resumes it (motion is re-planned only when the robot
/// is far from it, or when its condition failed and a new route was bound).
struct Route {
  world::Pose2 goal;
  std::vector<world::Pose2> path;  ///< from where the robot was when it was planned
  /// Where the place was when the goal was bound: an object that has moved since (thrown,
  /// slipped, pushed) farther than `kTargetMoved` needs a new goal.
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  static constexpr double kTargetMoved = 0.15;  ///< metres
  /// The goal was sampled for this arm so that every grasp family reaches the object from it
  /// (`BaseGoals::every_grasp_family`). On the way to such a goal (farther than `kAtGoal`
  /// from it, the object not moved), `reachable(arm, object)` asks for every family too:
  /// otherwise the drive would stop at the first pose where one grasp reaches, and when that
  /// grasp failed, the fallback to the other would have nothing to fall back on. At the goal
  /// one family is enough, as everywhere else: the pose was sampled for both, but a grasp
  /// found there can be marginal (a cube settling by 0.2 mm lost one), and failing the drive
  /// at its end for it would cost a new base pose and route.
  std::optional<std::size_t> every_grasp_family_arm{};
  static constexpr double kAtGoal = 0.02;  ///< metres
};

/// Base poses from which an arm reaches a place, nearest to the robot first.
struct BaseGoals {
  std::vector<world::Pose2> poses;
  /// Every grasp family of the arm reaches the object from each of them, not only one (a
  /// place that is not an object: false).
  bool every_grasp_family = false;
};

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

/// What the manipulation domain's predicates and actions share: the simulation, the tunables,
/// one seeded generator, the places and routes bound so far, and the geometric helpers (IK
/// over the URDF chains, validity through the world's FCL scene, OMPL queries). Single
/// threaded, like the executive.
class ManipulationContext {
 public:
  ManipulationContext(world::Simulation& sim, DomainParams params);

  world::Simulation& sim() { return sim_; }
  const world::Simulation& sim() const { return sim_; }
  const DomainParams& params() const { return params_; }
  std::mt19937_64& rng() { return rng_; }
  PlaceRegistry& places() { return places_; }
  const PlaceRegistry& places() const { return places_; }
  /// The planning-work meter: `PlanningMeter::Scope`s opened on it make queries planning.
  PlanningMeter& meter() { return meter_; }
  MotionStats& stats() { return meter_.stats(); }
  const MotionStats& stats() const { return meter_.stats(); }
  /// The whole-robot validity checks, and the robot's travel configuration.
  RobotChecker& checker() { return checker_; }
  const RobotChecker& checker() const { return checker_; }

  std::optional<std::size_t> arm_index(std::string_view arm) const;
  /// The world point a place stands for now (an object's centre, a region's centre at its
  /// floor, a placement's centre, the charger on the floor); nullopt for an unknown place or a
  /// removed object.
  std::optional<Eigen::Vector3d> place_point(std::string_view place) const;
  /// True for names of objects, regions, the charger or bound places.
  bool is_place(std::string_view place) const;
  /// The bodies a place stands for (its object, or the region or furniture of a bound
  /// place): reaching the place may touch them, so routes to it and sweeps of them ignore them.
  world::IgnoreSet place_bodies(std::string_view place) const;

  /// Adds to `ignore` every object that may be moved out of a base pose for reaching
  /// `place`: all but the place's own bodies and the objects the robot holds. False when
  /// there is none.
  bool ignore_movable_objects(std::string_view place, world::IgnoreSet& ignore) const;

  // ---- routes -----------------------------------------------------------------------------

  void set_route(std::string_view place, Route route);
  const Route* route(std::string_view place) const;
  /// Plans a base route from the current pose to `goal` around furniture and objects (except
  /// `ignore`); when there is none, around furniture only, so that an object in the way shows
  /// up as a blocker of `path_clear` instead of making the place unreachable.
  std::optional<Route> plan_route(const world::Pose2& goal, const world::IgnoreSet& ignore);
  /// The first movable body (object or mover) that the rest of the route to `place` runs
  /// into, ignoring what the robot holds and the place's own object, or else a mover standing
  /// over the place itself (`mover_over`); nullopt when clear. A place without a route is not
  /// clear: "blocked" by an empty name. Near the route, the rest is both the leg from the
  /// base's pose onto it and the route as planned from the point nearest the base, so that the
  /// answer does not swing with small moves of the base.
  std::optional<world::PathBlocker> route_blocker(std::string_view place);
  /// Every movable body on the rest of the route to `place`, in the order the drive meets
  /// them, at most `limit` of them, left out as `route_blocker` leaves them out; empty when
  /// the way is clear or no route is bound. Clearing the route needs each of them moved, not
  /// only the first: the planner gets one way to clear it per blocker.
  std::vector<world::PathBlocker> route_blockers(std::string_view place, std::size_t limit);
  /// What is left of a route from the base's current pose: the current pose, then the
  /// waypoints after the route point nearest to it. Empty when the base is farther than
  /// `route_reuse_distance` from the route.
  std::vector<world::Pose2> remaining_route(const Route& route) const;
  /// The first piece of furniture that the robot, as it drives (`travel_configuration`, held
  /// objects with it), runs into along `path`, apart from `ignore` and what the base touches
  /// where it stands now (the drive starts by leaving it); nullopt when there is none. A route
  /// was planned around furniture from where the robot stood then, and with what it held
  /// then: the stretch of `remaining_route` that joins the base's pose now to it was not.
  /// Swept at `DomainParams::route_sweep_resolution`, the base controller's own spacing.
  std::optional<world::PathBlocker> furniture_in_the_way(std::span<const world::Pose2> path,
                                                         world::IgnoreSet ignore) const;
  /// Planar distance from `point` to the nearest segment of any bound route (infinity when
  /// there is none): put-down spots keep clear of the ways the robot will drive.
  double distance_to_routes(const Eigen::Vector2d& point) const;

  // ---- reaching ---------------------------------------------------------------------------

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

  /// Base poses around `place` from which `arm` reaches it, nearest to the robot first: for
  /// an object, poses from which every grasp family reaches if any are found, else poses from
  /// which one does.
  /// When no free pose is found, poses where only other objects stand are taken (not the
  /// place's own object, not a held one): the route ends there, and `path_clear` names them.
  BaseGoals sample_base_poses(std::size_t arm, std::string_view place, std::size_t count);
  /// Binds a fresh base goal and route for reaching `place` with `arm` (the HBF binding of
  /// `MoveTo`); false, with `why_not`, when no base pose or no route exists.
  /// A release of a held object is bound, when it can be, to a base pose whose route does not
  /// pass over the release point (`route_passes_release`): up to this many further poses are
  /// drawn for one.
  bool bind_route(std::size_t arm, const std::string& place, std::string* why_not = nullptr);
  static constexpr int kReleaseRouteRetries = 3;
  /// Whether the drive along `route` passes over `point`, where `arm` is to release what it
  /// holds: the base's footprint, with the held object's reach, sweeps the point on the way,
  /// nearer than the route's goal is to it. False when `arm` holds nothing.
  bool route_passes_release(const Route& route, std::size_t arm,
                            const Eigen::Vector3d& point) const;

  // ---- arm motion --------------------------------------------------------------------------

  /// Joint-space path from `from` to `to` for `arm` at the current base: the straight line
  /// when it is free, else an OMPL plan; empty when neither works, with `why_not` saying
  /// what is in the way.
  std::vector<std::vector<double>> arm_path(std::size_t arm, std::span<const double> from,
                                            std::span<const double> to,
                                            const world::IgnoreSet& ignore,
                                            std::string* why_not = nullptr);

 private:
  /// What `path_clear` sweeps for `place`: the leg from the base to the rest of its route and
  /// that rest as planned (the whole route when the base is off it), and the bodies left out
  /// (furniture, the place's own, what is held); nullopt when no route is bound.
  struct RouteSweep {
    std::vector<std::vector<world::Pose2>> paths;
    world::IgnoreSet ignore;
  };
  std::optional<RouteSweep> route_sweep(std::string_view place) const;
  /// A route bound to `place` for every grasp family of `arm`, to an object that has not moved
  /// since.
  bool bound_for_every_grasp_family(std::size_t arm, std::string_view place,
                                    const Eigen::Vector3d& point) const;
  /// Whether the robot at joints `q`, swept along `path` at `DomainParams::route_sweep_resolution`
  /// (the base controller's own spacing, finer than a route is planned at), runs into anything
  /// apart from `ignore` and what it touches at the path's start.
  bool grazes_furniture(std::span<const world::Pose2> path, const world::ArmJoints& q,
                        world::IgnoreSet ignore) const;

  struct ReachCacheEntry {
    world::Pose2 base;
    Eigen::Vector3d target;
    bool reachable = false;
    std::vector<Eigen::Vector3d> movers;  ///< where the movers were (`mover_positions`)
  };

  world::Simulation& sim_;
  DomainParams params_;
  std::mt19937_64 rng_;
  PlaceRegistry places_;
  std::map<std::string, Route, std::less<>> routes_;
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
  PlanningMeter meter_;
  QuerySeeds query_seeds_;
  RobotChecker checker_;
};

}  // namespace pabt::planner::manipulation
