#include "planner/manipulation/route_binder.hpp"

#include <algorithm>
#include <cmath>

#include "planner/manipulation/place_geometry.hpp"
#include "planner/manipulation/route_clearance.hpp"
#include "planner/sampling/base_pose_sampler.hpp"
#include "planner/stopwatch.hpp"

namespace pabt::planner::manipulation {

RouteBinder::RouteBinder(world::Simulation& sim, const DomainParams& params,
                         const PlaceRegistry& places, RobotChecker& checker, PlanningMeter& meter,
                         RouteBook& routes, ReachPlanner& reach, std::mt19937_64& rng)
    : sim_(sim),
      params_(params),
      places_(places),
      checker_(checker),
      meter_(meter),
      routes_(routes),
      reach_(reach),
      rng_(rng) {}

bool RouteBinder::bind_route(std::size_t arm, const std::string& place, std::string* why_not) {
  const auto point = place_point(sim_, places_, place);
  if (!point) {
    if (why_not != nullptr) *why_not = "'" + place + "' is not a place in the world now";
    return false;
  }
  const std::string& arm_name = sim_.robot().arm(arm).name;
  BaseGoals goals = sample_base_poses(arm, place, 1);
  if (goals.poses.empty()) {
    if (why_not != nullptr) {
      *why_not = "no free base pose from which '" + arm_name + "' reaches '" + place + "'";
    }
    return false;
  }
  auto route = routes_.plan_route(goals.poses.front(), place_bodies(sim_, places_, place));
  if (!route) {
    if (why_not != nullptr) *why_not = "no route to '" + place + "'";
    return false;
  }
  // A release from a pose that the drive reaches by passing over the release point seals the
  // robot in wherever that point lies in a narrow way (a bay of a dead-end alcove, placed from
  // its far side): the way back runs into the object just placed. A few more base poses are
  // drawn for one whose route keeps clear of the point; with none, the first stands.
  for (int extra = 0; extra < kReleaseRouteRetries && route_passes_release(*route, arm, *point);
       ++extra) {
    BaseGoals other = sample_base_poses(arm, place, 1);
    if (other.poses.empty()) break;
    auto other_route = routes_.plan_route(other.poses.front(), place_bodies(sim_, places_, place));
    if (!other_route || route_passes_release(*other_route, arm, *point)) continue;
    goals = std::move(other);
    route = std::move(other_route);
  }
  route->target = *point;
  if (goals.every_grasp_family) route->every_grasp_family_arm = arm;
  if (route_passes_release(*route, arm, *point)) route->release_rebinds_left = kReleaseRebinds;
  routes_.set_route(place, std::move(*route));
  return true;
}

bool RouteBinder::rebind_route_over_release(std::size_t arm, const std::string& place) {
  const Route* bound = routes_.route(place);
  const auto point = place_point(sim_, places_, place);
  if (bound == nullptr || !point || bound->release_rebinds_left <= 0 ||
      !route_passes_release(*bound, arm, *point)) {
    return false;
  }
  Route kept = *bound;
  --kept.release_rebinds_left;
  if (!bind_route(arm, place)) {
    routes_.set_route(place, std::move(kept));
    return false;
  }
  const Route* fresh = routes_.route(place);
  if (route_passes_release(*fresh, arm, *point)) {
    routes_.set_route(place, std::move(kept));  // no better: keep the route the conditions saw
    return false;
  }
  return true;
}

bool RouteBinder::route_passes_release(const Route& route, std::size_t arm,
                                       const Eigen::Vector3d& point) const {
  const auto held = sim_.held_object(sim_.robot().arm(arm).name);
  if (!held || route.path.size() < 2) return false;
  const double clearance = footprint_radius(sim_.robot(), checker_.travel_configuration()) +
                           object_reach(sim_.object_spec(*held).shape);
  const world::Pose2 at{point.x(), point.y(), 0.0};
  // Nearer than the goal itself is, by a margin that the goal's own approach (its last segment
  // ending there) never makes up: the drive goes past the point, not up to it.
  const double to_goal = std::hypot(route.goal.x - at.x, route.goal.y - at.y);
  const double nearest = std::min(clearance, to_goal - params_.release_route_past_goal);
  for (std::size_t i = 0; i + 1 < route.path.size(); ++i) {
    if (world::distance_to_segment(at, route.path[i], route.path[i + 1]) < nearest) return true;
  }
  return false;
}

BaseGoals RouteBinder::sample_base_poses(std::size_t arm, std::string_view place,
                                         std::size_t count) {
  const auto point = place_point(sim_, places_, place);
  if (!point) return {};
  world::IgnoreSet ignore;
  ignore.add(world::BodyCategory::Mover);
  // The base must not stand on the object it reaches for (it would push it away on arrival).
  const world::ArmJoints q = checker_.travel_configuration();
  const BaseValidity free = [&](const world::Pose2& p) {
    return checker_.robot_free(p, q, ignore);
  };
  const bool is_object = sim_.object_exists(place);
  // An object is held through a fallback over its grasp families (Pick, then PickSide): a base
  // pose from which both reach keeps that fallback alive when one grasp fails, so such poses
  // are sought first, and a pose from which one family reaches is taken only when none is found.
  bool every_family = is_object;
  const ReachIk reach = [&](const world::Pose2& base,
                            const Eigen::Vector3d&) -> std::optional<std::vector<double>> {
    std::optional<ReachPlan> plan;
    if (!is_object) {
      plan = reach_.plan_release(arm, *point, base);
    } else if (!every_family) {
      plan = reach_.plan_grasp(arm, place, base);
    } else if ((plan = reach_.plan_grasp(arm, place, base, GraspFamily::TopDown))) {
      if (!reach_.plan_grasp(arm, place, base, GraspFamily::Side)) plan.reset();
    }
    if (!plan) return std::nullopt;
    return plan->q_target;
  };
  BasePoseOptions options;
  options.min_radius = params_.base_goal_min_radius;
  options.max_radius = params_.base_goal_max_radius;
  options.heading_jitter = sim_.robot().arms().size() > 1 ? 0.7 : 0.2;
  const auto& floor = sim_.spec().physics;
  options.bounds = PlanarBounds{floor.floor_min, floor.floor_max};
  options.prefer_near = sim_.base_pose();
  options.near_side_share = 0.5;
  options.count = count;
  options.max_tries = static_cast<std::size_t>(params_.base_pose_tries);
  Stopwatch sw;
  const PlanningMeter::Scope planning(meter_);
  // Movers are left out of the reach tests, as they are of the base's validity and the routes:
  // a cart standing over the place now does not make it unreachable for good. `path_clear`
  // sees it there, and the tree waits for it to leave.
  const RobotChecker::MoversIgnored movers_ignored(checker_);
  // The search for a pose from which both families reach gets a third of the tries: when it
  // finds none in those, there is seldom one (a can too low for side grasps), and each of its
  // tries costs two grasp tests. It looks on the robot's side only: a pose from which one
  // family reaches on this side is better than one for both beyond the object, to which the
  // drive may pass the object and push it (a blocker in a doorway).
  BasePoseOptions every_family_options = options;
  every_family_options.max_tries = std::max<std::size_t>(1, options.max_tries / 3);
  every_family_options.near_side_share = 1.0;
  auto samples = planner::sample_base_poses(*point, free, reach, rng_,
                                            every_family ? every_family_options : options);
  if (every_family && samples.values.empty()) {
    every_family = false;
    samples = planner::sample_base_poses(*point, free, reach, rng_, options);
  }
  if (samples.values.empty() && ignore_movable_objects(place, ignore)) {
    // Only poses where other objects stand reach the place (a bay behind one already filled,
    // in a dead end as narrow as the base): take one of those. The route ends there, so the
    // objects on it are blockers of its `path_clear`, moved aside like any other, instead of
    // the place being unreachable.
    samples = planner::sample_base_poses(*point, free, reach, rng_, options);
  }
  meter_.stats().planning_cpu_seconds += sw.cpu_seconds();
  BaseGoals out;
  out.every_grasp_family = every_family && !samples.values.empty();
  for (const auto& s : samples.values)
    out.poses.push_back(s.base);
  return out;
}

bool RouteBinder::ignore_movable_objects(std::string_view place, world::IgnoreSet& ignore) const {
  const world::IgnoreSet own = place_bodies(sim_, places_, place);
  bool any = false;
  for (const std::string& name : sim_.object_names()) {
    if (own.ignores_name(name)) continue;  // the base must not stand on what it reaches for
    bool held = false;
    for (const auto& arm : sim_.robot().arms())
      held = held || sim_.held_object(arm.name) == name;
    if (held) continue;  // it moves with the robot: it must clear the world where it stands
    ignore.add(name);
    any = true;
  }
  return any;
}

}  // namespace pabt::planner::manipulation
