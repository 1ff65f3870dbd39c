#pragma once

// Route binding in the manipulation domain (HBF's binding of `MoveTo`'s continuous
// parameters): base poses sampled around a place from which an arm reaches it, and the route
// planned to one of them. Its own owner because it joins the two planners it draws on: the
// reach tests (reach_planner.hpp) judge a base pose, the route book (route_book.hpp) plans the
// way to it and keeps it.

#include <cstddef>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "planner/manipulation/domain_params.hpp"
#include "planner/manipulation/places.hpp"
#include "planner/manipulation/planning_meter.hpp"
#include "planner/manipulation/reach_planner.hpp"
#include "planner/manipulation/robot_checker.hpp"
#include "planner/manipulation/route_book.hpp"
#include "world/collision_scene.hpp"
#include "world/pose.hpp"
#include "world/simulation.hpp"

namespace pabt::planner::manipulation {

/// Base poses from which an arm reaches a place, nearest to the robot first.
struct BaseGoals {
  std::vector<world::Pose2> poses;
  /// Every grasp family of the arm reaches the object from each of them, not only one (a
  /// place that is not an object: false).
  bool every_grasp_family = false;
};

/// Binds base goals and routes for reaching places. Single threaded.
class RouteBinder {
 public:
  RouteBinder(world::Simulation& sim, const DomainParams& params, const PlaceRegistry& places,
              RobotChecker& checker, PlanningMeter& meter, RouteBook& routes, ReachPlanner& reach,
              std::mt19937_64& rng);

  /// Adds to `ignore` every object that may be moved out of a base pose for reaching
  /// `place`: all but the place's own bodies and the objects the robot holds. False when
  /// there is none.
  bool ignore_movable_objects(std::string_view place, world::IgnoreSet& ignore) const;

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
  /// How often a route bound over its release point is bound again when its drive starts
  /// (`MoveTo`): the poses on the near side were taken when it was bound (an object placed
  /// there since, which the tree then moved away), and the robot would shut itself in.
  static constexpr int kReleaseRebinds = 2;
  /// Binds `place` afresh when its route passes over its release point and rebinds are left;
  /// keeps the route when the new one is no better. True when the route changed.
  bool rebind_route_over_release(std::size_t arm, const std::string& place);
  /// Whether the drive along `route` passes over `point`, where `arm` is to release what it
  /// holds: the base's footprint, with the held object's reach, sweeps the point on the way,
  /// nearer than the route's goal is to it. False when `arm` holds nothing.
  bool route_passes_release(const Route& route, std::size_t arm,
                            const Eigen::Vector3d& point) const;

 private:
  world::Simulation& sim_;
  const DomainParams& params_;
  const PlaceRegistry& places_;
  RobotChecker& checker_;
  PlanningMeter& meter_;
  RouteBook& routes_;
  ReachPlanner& reach_;
  std::mt19937_64& rng_;
};

}  // namespace pabt::planner::manipulation
