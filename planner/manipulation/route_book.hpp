#pragma once

// The route book of the manipulation domain: the base routes bound to places, their planning
// (OMPL over the floor, with the robot checked by `RobotChecker`), and what stands on the rest
// of them (`path_clear`, `blocks`). Its own owner because routes are state shared by the
// conditions that sweep them and the actions that drive them, and because most fixes of the
// drive touch only them.

#include <cstddef>
#include <map>
#include <optional>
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
  /// The route passes over the release point it was bound for (`RouteBinder::bind_route`
  /// found no pose whose route keeps clear of it, in the world as it was then): how many more
  /// times the drive may bind afresh before it starts, when what stood in the way may have
  /// moved.
  int release_rebinds_left = 0;
};

/// The routes bound so far, one per place, and the queries on them. Single threaded.
class RouteBook {
 public:
  RouteBook(world::Simulation& sim, const DomainParams& params, const PlaceRegistry& places,
            RobotChecker& checker, PlanningMeter& meter, QuerySeeds& seeds);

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

 private:
  /// What `path_clear` sweeps for `place`: the leg from the base to the rest of its route and
  /// that rest as planned (the whole route when the base is off it), and the bodies left out
  /// (furniture, the place's own, what is held); nullopt when no route is bound.
  struct RouteSweep {
    std::vector<std::vector<world::Pose2>> paths;
    world::IgnoreSet ignore;
  };
  std::optional<RouteSweep> route_sweep(std::string_view place) const;
  /// Whether the robot at joints `q`, swept along `path` at `DomainParams::route_sweep_resolution`
  /// (the base controller's own spacing, finer than a route is planned at), runs into anything
  /// apart from `ignore` and what it touches at the path's start.
  bool grazes_furniture(std::span<const world::Pose2> path, const world::ArmJoints& q,
                        world::IgnoreSet ignore) const;

  world::Simulation& sim_;
  const DomainParams& params_;
  const PlaceRegistry& places_;
  RobotChecker& checker_;
  PlanningMeter& meter_;
  QuerySeeds& query_seeds_;
  std::map<std::string, Route, std::less<>> routes_;
};

}  // namespace pabt::planner::manipulation
