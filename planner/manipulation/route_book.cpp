#include "planner/manipulation/route_book.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/manipulation/mover_checks.hpp"
#include "planner/manipulation/place_geometry.hpp"
#include "planner/motion/base_clearance.hpp"
#include "planner/motion/base_planner.hpp"
#include "planner/stopwatch.hpp"
#include "world/base_path_follower.hpp"

namespace pabt::planner::manipulation {

RouteBook::RouteBook(world::Simulation& sim, const DomainParams& params,
                     const PlaceRegistry& places, RobotChecker& checker, PlanningMeter& meter,
                     QuerySeeds& seeds)
    : sim_(sim),
      params_(params),
      places_(places),
      checker_(checker),
      meter_(meter),
      query_seeds_(seeds) {}

void RouteBook::set_route(std::string_view place, Route route) {
  routes_.insert_or_assign(std::string(place), std::move(route));
}

const Route* RouteBook::route(std::string_view place) const {
  const auto it = routes_.find(place);
  return it == routes_.end() ? nullptr : &it->second;
}

std::optional<Route> RouteBook::plan_route(const world::Pose2& goal,
                                           const world::IgnoreSet& ignore) {
  const world::Pose2 start = sim_.base_pose();
  const auto& floor = sim_.spec().physics;
  const PlanarBounds whole_floor{floor.floor_min, floor.floor_max};
  // First in the box around the start and the goal, grown by a margin for detours and clipped
  // to the floor; over the whole floor only when no route is found in the box. A route's
  // search then samples the part of the room the route can use, and its work does not grow
  // with the size of the room (bench/README.md, "The work counted").
  const Eigen::Vector2d from(start.x, start.y), to(goal.x, goal.y);
  const Eigen::Vector2d margin = Eigen::Vector2d::Constant(params_.route_window_margin);
  const PlanarBounds window{(from.cwiseMin(to) - margin).cwiseMax(whole_floor.min),
                            (from.cwiseMax(to) + margin).cwiseMin(whole_floor.max)};
  std::vector<PlanarBounds> search_areas{window};
  if (window.min != whole_floor.min || window.max != whole_floor.max)
    search_areas.push_back(whole_floor);
  Stopwatch sw;
  const PlanningMeter::Scope planning(meter_);
  std::optional<Route> route;
  // The bodies in `ignore` (the place's object or furniture) may touch the base only near an
  // end of the route that already touches them (it starts next to what it just reached for, or
  // drives onto a place), never on the way: a route through the cube it drives to would push
  // the cube away before the arm gets to it.
  const world::ArmJoints q = checker_.travel_configuration();
  world::IgnoreSet movers;
  movers.add(world::BodyCategory::Mover);
  const auto touches = [&](const world::Pose2& p) { return !checker_.robot_free(p, q, movers); };
  const bool start_touches = touches(start);
  const bool goal_touches = touches(goal);
  const auto at_an_end = [&](const world::Pose2& p) {
    return (start_touches &&
            std::hypot(p.x - start.x, p.y - start.y) < params_.route_end_contact_radius) ||
           (goal_touches &&
            std::hypot(p.x - goal.x, p.y - goal.y) < params_.route_end_contact_radius);
  };
  // Around furniture and objects first, then around furniture only; each in the window first.
  struct Attempt {
    bool avoid_objects;
    PlanarBounds area;
  };
  std::vector<Attempt> attempts;
  for (const bool avoid_objects : {true, false}) {
    for (const PlanarBounds& area : search_areas)
      attempts.push_back({avoid_objects, area});
  }
  for (const Attempt& attempt : attempts) {
    world::IgnoreSet on_the_way;
    on_the_way.add(world::BodyCategory::Mover);
    if (!attempt.avoid_objects) on_the_way.add(world::BodyCategory::Object);
    world::IgnoreSet at_ends = ignore;
    at_ends.add(world::BodyCategory::Mover);
    if (!attempt.avoid_objects) at_ends.add(world::BodyCategory::Object);
    const BaseValidity valid = [&](const world::Pose2& p) {
      return checker_.robot_free(p, q, on_the_way) ||
             (at_an_end(p) && checker_.robot_free(p, q, at_ends));
    };
    PlanOptions options;
    options.time_budget = params_.motion_time_budget;
    options.search_checks = params_.motion_search_checks;
    options.seed = query_seeds_.next();
    // Twice as fine as `path_clear` sweeps the route: both check at discrete poses, and a route
    // checked as coarsely could pass a thin contact (a gripper over a cube) between two of its
    // checks that one of path_clear's then finds: an object "in the way" of a route planned
    // around it.
    options.resolution = 0.5 * params_.path_check_resolution;
    ++meter_.stats().base_plans;
    BasePlan plan = plan_base_path(start, goal, attempt.area, valid, options);
    if (plan.success && grazes_furniture(plan.path, q, at_ends)) {
      // Checked at its resolution the route passed, but swept as the base will drive it, it
      // grazes an edge between two checks, and the drive would stop against it. Plan again
      // keeping `route_clearance` from everything, except near the ends, where the base may
      // stand close to what it reaches over; keep the first route when that finds none.
      const BaseValidity clear =
          with_clearance(valid, params_.route_clearance, params_.route_end_contact_radius);
      const BaseValidity kept = [&](const world::Pose2& p) {
        const bool near_end =
            std::hypot(p.x - start.x, p.y - start.y) < params_.route_end_contact_radius ||
            std::hypot(p.x - goal.x, p.y - goal.y) < params_.route_end_contact_radius;
        return near_end ? valid(p) : clear(p);
      };
      options.seed = query_seeds_.next();
      ++meter_.stats().base_plans;
      BasePlan wide = plan_base_path(start, goal, attempt.area, kept, options);
      if (wide.success) {
        plan = std::move(wide);
      } else {
        ++meter_.stats().failed_plans;
        if (wide.out_of_time) ++meter_.stats().timed_out_plans;
      }
    }
    if (plan.success) {
      route = Route{goal, plan.path};
      break;
    }
    ++meter_.stats().failed_plans;
    if (plan.out_of_time) ++meter_.stats().timed_out_plans;
  }
  meter_.stats().planning_cpu_seconds += sw.cpu_seconds();
  return route;
}

bool RouteBook::grazes_furniture(std::span<const world::Pose2> path, const world::ArmJoints& q,
                                 world::IgnoreSet ignore) const {
  if (path.empty()) return false;
  const world::CollisionScene& scene = sim_.collision_scene();
  // What the robot touches where it starts does not stop the drive (the base controller lets
  // it move away from a body it touches).
  for (int guard = 0; guard < 4; ++guard) {
    const auto touching = scene.robot_config_collision(path.front(), q, ignore);
    if (!touching) break;
    ignore.add(*touching);
  }
  return scene.first_base_path_blocker(path, q, ignore, params_.route_sweep_resolution).has_value();
}

std::vector<world::Pose2> RouteBook::remaining_route(const Route& route) const {
  const world::Pose2 here = sim_.base_pose();
  if (route.path.size() < 2) return {};
  std::size_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < route.path.size(); ++i) {
    const double d = world::distance_to_segment(here, route.path[i], route.path[i + 1]);
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  if (best_d > params_.route_reuse_distance) return {};
  std::vector<world::Pose2> rest{here};
  rest.insert(rest.end(), route.path.begin() + static_cast<std::ptrdiff_t>(best) + 1,
              route.path.end());
  return rest;
}

std::optional<world::PathBlocker> RouteBook::furniture_in_the_way(
    std::span<const world::Pose2> path, world::IgnoreSet ignore) const {
  if (path.empty()) return std::nullopt;
  ignore.add(world::BodyCategory::Object);  // path_clear's business, not the route's
  ignore.add(world::BodyCategory::Mover);
  const world::ArmJoints q = checker_.travel_configuration();
  const world::CollisionScene& scene = sim_.collision_scene();
  // As the base will drive it (and as plan_route sweeps what it found): a join back onto the
  // route, or the rest of one, checked at the planner's spacing could graze a corner between
  // two checks, and the drive would stop against it.
  const double resolution = params_.route_sweep_resolution;
  // A few bodies at most touch the base where it stands (a wall it was pushed against).
  for (int guard = 0; guard < 4; ++guard) {
    const auto touching = scene.first_base_path_blocker(path.first(1), q, ignore, resolution);
    if (!touching) break;
    ignore.add(touching->body);
  }
  return scene.first_base_path_blocker(path, q, ignore, resolution);
}

double RouteBook::distance_to_routes(const Eigen::Vector2d& point) const {
  double best = std::numeric_limits<double>::infinity();
  const world::Pose2 p{point.x(), point.y(), 0.0};
  for (const auto& [name, route] : routes_) {
    for (std::size_t i = 0; i + 1 < route.path.size(); ++i) {
      best = std::min(best, world::distance_to_segment(p, route.path[i], route.path[i + 1]));
    }
  }
  return best;
}

std::optional<RouteBook::RouteSweep> RouteBook::route_sweep(std::string_view place) const {
  const Route* r = route(place);
  if (r == nullptr) return std::nullopt;
  RouteSweep sweep;
  std::vector<world::Pose2> from_here = remaining_route(*r);
  if (from_here.empty()) {
    sweep.paths.push_back(r->path);  // off the route: judge the route as planned
  } else {
    // The leg from here is what the drive takes; the rest of the route as planned, from the
    // point of it nearest to the base, is swept too. The leg alone swings with the base's
    // pose: an object beside the way is "clear" from one pose within reach of the route and
    // "in the way" from the next, and the robot shuttles between clearing the way and using
    // it. Both must be clear.
    sweep.paths.push_back(std::move(from_here));
    const world::Pose2 here = sim_.base_pose();
    std::size_t best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i + 1 < r->path.size(); ++i) {
      const double d = world::distance_to_segment(here, r->path[i], r->path[i + 1]);
      if (d < best_d) {
        best_d = d;
        best = i;
      }
    }
    const world::Pose2& a = r->path[best];
    const world::Pose2& b = r->path[best + 1];
    const Eigen::Vector2d ab = b.position() - a.position();
    const double len2 = ab.squaredNorm();
    const double f =
        len2 < 1e-12 ? 0.0 : std::clamp((here.position() - a.position()).dot(ab) / len2, 0.0, 1.0);
    std::vector<world::Pose2> planned{world::interpolate(a, b, f)};
    planned.insert(planned.end(), r->path.begin() + static_cast<std::ptrdiff_t>(best) + 1,
                   r->path.end());
    sweep.paths.push_back(std::move(planned));
  }
  sweep.ignore = place_bodies(sim_, places_, place);
  sweep.ignore.add(world::BodyCategory::Furniture);  // the route was planned around it
  for (const auto& arm : sim_.robot().arms()) {
    if (auto held = sim_.held_object(arm.name)) sweep.ignore.add(*held);
  }
  return sweep;
}

std::optional<world::PathBlocker> RouteBook::route_blocker(std::string_view place) {
  const auto sweep = route_sweep(place);
  if (!sweep) return world::PathBlocker{};
  // With the arms as they will be on the drive (tucked), not as they are now: an arm still out
  // from a put-down sweeps wider than the robot that drives, and "blocks" the route with a
  // cube it would pass.
  const world::ArmJoints q = checker_.travel_configuration();
  for (const std::vector<world::Pose2>& path : sweep->paths) {
    if (path.size() < 2) continue;
    if (auto b = sim_.collision_scene().first_base_path_blocker(path, q, sweep->ignore,
                                                                params_.path_check_resolution))
      return b;
  }
  // The end of the way: a mover standing over the place itself (a cart parked on the dock).
  const auto point = place_point(sim_, places_, place);
  const std::vector<world::Pose2>& path = sweep->paths.back();
  if (path.empty()) return std::nullopt;
  if (const auto mover = point ? mover_over(sim_, *point) : std::nullopt) {
    return world::PathBlocker{*mover, world::BodyCategory::Mover,
                              path.size() >= 2 ? path.size() - 2 : 0, path.back()};
  }
  return std::nullopt;
}

std::vector<world::PathBlocker> RouteBook::route_blockers(std::string_view place,
                                                          std::size_t limit) {
  std::vector<world::PathBlocker> out;
  auto sweep = route_sweep(place);
  if (!sweep) return out;
  const world::ArmJoints q = checker_.travel_configuration();
  for (const std::vector<world::Pose2>& path : sweep->paths) {
    if (path.size() < 2) continue;
    while (out.size() < limit) {
      auto b = sim_.collision_scene().first_base_path_blocker(path, q, sweep->ignore,
                                                              params_.path_check_resolution);
      if (!b) break;
      sweep->ignore.add(b->body);
      out.push_back(std::move(*b));
    }
  }
  return out;
}

}  // namespace pabt::planner::manipulation
