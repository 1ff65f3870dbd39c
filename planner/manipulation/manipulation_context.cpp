#include "planner/manipulation/manipulation_context.hpp"

#include "planner/manipulation/mover_checks.hpp"
#include "planner/manipulation/route_clearance.hpp"

#include <algorithm>
#include <cmath>

#include "planner/motion/arm_planner.hpp"
#include "planner/motion/base_clearance.hpp"
#include "planner/motion/base_planner.hpp"
#include "planner/motion/ik_solver.hpp"
#include "planner/sampling/base_pose_sampler.hpp"
#include "planner/sampling/grasp_sampler.hpp"
#include "planner/stopwatch.hpp"
#include "world/base_path_follower.hpp"
#include "world/names.hpp"

namespace pabt::planner::manipulation {

namespace {

// The world's TCP frame has its x axis along the approach; the geometry modules' TCP frame
// has z along it (planner/motion/callbacks.hpp). This rotation takes the second to the first:
// motion z = world x, motion y = world y, motion x = world −z.
const Eigen::Matrix3d kWorldTcpToMotionTcp = (Eigen::Matrix3d() << 0, 0, 1,  //
                                              0, 1, 0,                       //
                                              -1, 0, 0)
                                                 .finished();

Eigen::Isometry3d motion_tcp(const Eigen::Isometry3d& world_tcp) {
  Eigen::Isometry3d t = world_tcp;
  t.linear() = world_tcp.linear() * kWorldTcpToMotionTcp;
  return t;
}

// "arm|place": what the reach cache (with the held object appended) and the refuted reaches
// are keyed by.
std::string reach_key(std::string_view arm, std::string_view place) {
  return std::string(arm) + "|" + std::string(place);
}

// A release approach whose direction rises more steeply than this (its cosine with the world's
// up) is not tried: the arm cannot put an object down from below.
constexpr double kHighestReleaseApproach = 0.1;

// What the failed put-down searches of an object are counted under (no place is named so).
std::string put_down_key(std::string_view object) {
  return "put-down|" + std::string(object);
}

// How near its start or goal a route may touch the place's own bodies: the base's half
// diagonal (0.35 m for the robots in scenarios/robots) and a margin.
constexpr double kEndContactRadius = 0.4;

bool near_pose(const world::Pose2& a, const world::Pose2& b) {
  return std::abs(a.x - b.x) < 1e-3 && std::abs(a.y - b.y) < 1e-3 &&
         std::abs(world::wrap_angle(a.theta - b.theta)) < 1e-3;
}

JointLimits limits_of(const world::ArmModel& arm) {
  JointLimits l;
  for (const auto& j : arm.joints) {
    l.lower.push_back(j.lower);
    l.upper.push_back(j.upper);
    l.wraps.push_back(j.wraps() ? 1 : 0);
  }
  return l;
}

}  // namespace

std::pair<world::Shape, Eigen::Isometry3d> resting_frame(const world::Shape& shape,
                                                         const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d r = pose.linear();
  if (shape.type == world::ShapeType::Sphere) {
    // Any orientation is the same ball: keep the position, look along the world axes.
    Eigen::Isometry3d upright = Eigen::Isometry3d::Identity();
    upright.translation() = pose.translation();
    return {shape, upright};
  }
  if (shape.type != world::ShapeType::Box) return {shape, pose};
  int k = 0;  // the body axis that points most nearly up
  for (int i = 1; i < 3; ++i) {
    if (std::abs(r(2, i)) > std::abs(r(2, k))) k = i;
  }
  const int i = (k + 1) % 3, j = (k + 2) % 3;
  const double s = r(2, k) >= 0.0 ? 1.0 : -1.0;
  Eigen::Isometry3d upright = pose;
  upright.linear().col(0) = r.col(i);
  upright.linear().col(1) = s * r.col(j);
  upright.linear().col(2) = s * r.col(k);
  world::Shape turned = shape;
  turned.size = Eigen::Vector3d(shape.size[i], shape.size[j], shape.size[k]);
  return {turned, upright};
}

ManipulationContext::ManipulationContext(world::Simulation& sim, DomainParams params)
    : sim_(sim),
      params_(params),
      rng_(params.seed),
      query_seeds_(params.seed),
      checker_(sim, meter_) {}

std::optional<std::size_t> ManipulationContext::arm_index(std::string_view arm) const {
  return sim_.robot().find_arm(arm);
}

bool ManipulationContext::is_place(std::string_view place) const {
  return place_point(place).has_value();
}

std::optional<Eigen::Vector3d> ManipulationContext::place_point(std::string_view place) const {
  if (sim_.object_exists(place)) return sim_.object_pose(place).translation();
  for (const auto& r : sim_.spec().regions) {
    if (r.name == place) {
      return Eigen::Vector3d(0.5 * (r.min.x() + r.max.x()), 0.5 * (r.min.y() + r.max.y()),
                             r.min.z());
    }
  }
  if (const auto& c = sim_.spec().charger; c && c->name == place) {
    return Eigen::Vector3d(c->position.x(), c->position.y(), 0.0);
  }
  if (const Place* p = places_.find(place)) {
    if (p->kind == PlaceKind::BasePose) return Eigen::Vector3d(p->base.x, p->base.y, 0.0);
    return p->pose.translation();
  }
  return std::nullopt;
}

world::IgnoreSet ManipulationContext::place_bodies(std::string_view place) const {
  world::IgnoreSet bodies;
  if (sim_.object_exists(place)) bodies.add(place);
  if (const Place* p = places_.find(place); p != nullptr && !p->entity.empty())
    bodies.add(p->entity);
  return bodies;
}

// ---- routes -------------------------------------------------------------------------------

void ManipulationContext::set_route(std::string_view place, Route route) {
  routes_.insert_or_assign(std::string(place), std::move(route));
}

const Route* ManipulationContext::route(std::string_view place) const {
  const auto it = routes_.find(place);
  return it == routes_.end() ? nullptr : &it->second;
}

std::optional<Route> ManipulationContext::plan_route(const world::Pose2& goal,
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
    return (start_touches && std::hypot(p.x - start.x, p.y - start.y) < kEndContactRadius) ||
           (goal_touches && std::hypot(p.x - goal.x, p.y - goal.y) < kEndContactRadius);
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
      const BaseValidity clear = with_clearance(valid, params_.route_clearance, kEndContactRadius);
      const BaseValidity kept = [&](const world::Pose2& p) {
        const bool near_end = std::hypot(p.x - start.x, p.y - start.y) < kEndContactRadius ||
                              std::hypot(p.x - goal.x, p.y - goal.y) < kEndContactRadius;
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

bool ManipulationContext::grazes_furniture(std::span<const world::Pose2> path,
                                           const world::ArmJoints& q,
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

std::vector<world::Pose2> ManipulationContext::remaining_route(const Route& route) const {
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

std::optional<world::PathBlocker> ManipulationContext::furniture_in_the_way(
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

double ManipulationContext::distance_to_routes(const Eigen::Vector2d& point) const {
  double best = std::numeric_limits<double>::infinity();
  const world::Pose2 p{point.x(), point.y(), 0.0};
  for (const auto& [name, route] : routes_) {
    for (std::size_t i = 0; i + 1 < route.path.size(); ++i) {
      best = std::min(best, world::distance_to_segment(p, route.path[i], route.path[i + 1]));
    }
  }
  return best;
}

std::optional<ManipulationContext::RouteSweep> ManipulationContext::route_sweep(
    std::string_view place) const {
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
  sweep.ignore = place_bodies(place);
  sweep.ignore.add(world::BodyCategory::Furniture);  // the route was planned around it
  for (const auto& arm : sim_.robot().arms()) {
    if (auto held = sim_.held_object(arm.name)) sweep.ignore.add(*held);
  }
  return sweep;
}

std::optional<world::PathBlocker> ManipulationContext::route_blocker(std::string_view place) {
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
  const auto point = place_point(place);
  const std::vector<world::Pose2>& path = sweep->paths.back();
  if (path.empty()) return std::nullopt;
  if (const auto mover = point ? mover_over(sim_, *point) : std::nullopt) {
    return world::PathBlocker{*mover, world::BodyCategory::Mover,
                              path.size() >= 2 ? path.size() - 2 : 0, path.back()};
  }
  return std::nullopt;
}

std::vector<world::PathBlocker> ManipulationContext::route_blockers(std::string_view place,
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

// ---- reaching -----------------------------------------------------------------------------

std::optional<std::vector<double>> ManipulationContext::solve_ik(std::size_t arm,
                                                                 const world::Pose2& base,
                                                                 const Eigen::Vector3d& position,
                                                                 const Eigen::Vector3d& approach,
                                                                 std::span<const double> seed_q) {
  const world::RobotModel& model = sim_.robot();
  const ForwardKinematics fk = [&](std::span<const double> q) {
    return motion_tcp(model.tcp_pose(arm, q, base));
  };
  // Finite differences, not the analytic Jacobian (`solve_ik(fk, jacobian, ...)`, about twice
  // as fast, docs/motion.md): the two agree only to about 1e-4 rad, so switching would change
  // every library trajectory, and the shipped robots' runs are kept repeatable to the byte.
  // At 54 us a 7-DOF solve is well inside its 1 ms budget either way (bench/ik_bench.cpp).
  IkTarget target;
  target.position = position;
  target.approach_axis = approach;
  target.position_tolerance = 2e-3;
  target.angle_tolerance = 0.05;
  IkOptions options;
  options.seed.assign(seed_q.begin(), seed_q.end());
  // The same question gets the same answer: a condition that asks whether the arm reaches a
  // place must agree with the action that then reaches for it, so IK restarts are seeded by
  // the domain seed alone, not by a running counter.
  options.max_restarts = 8;
  options.rng_seed = params_.seed;
  meter_.count_ik_solve();
  IkResult r = planner::solve_ik(fk, limits_of(model.arm(arm)), target, options);
  if (!r.success) return std::nullopt;
  return std::move(r.q);
}

namespace {

// Furniture the object rests on: a grasp or a release may touch it.
world::IgnoreSet support_of(const world::Simulation& sim, const Eigen::Vector3d& bottom) {
  world::IgnoreSet ignore{world::kFloorName};
  for (const auto& f : sim.spec().furniture) {
    const Eigen::Vector3d lo = f.position - 0.5 * f.size, hi = f.position + 0.5 * f.size;
    if (bottom.x() >= lo.x() && bottom.x() <= hi.x() && bottom.y() >= lo.y() &&
        bottom.y() <= hi.y() && std::abs(bottom.z() - hi.z()) < 0.03) {
      ignore.add(f.name);
    }
  }
  return ignore;
}

}  // namespace

bool ManipulationContext::beyond_reach(std::size_t arm, const world::Pose2& base,
                                       const Eigen::Vector3d& point, double slack) const {
  const world::RobotModel& model = sim_.robot();
  return (model.workspace_centre(arm, base) - point).norm() >
         model.arm(arm).workspace_radius + slack;
}

std::optional<ReachPlan> ManipulationContext::plan_grasp(std::size_t arm, std::string_view object,
                                                         const world::Pose2& base,
                                                         GraspFamily family, std::size_t skip) {
  if (!sim_.object_exists(object)) return std::nullopt;
  const auto [shape, obj] = resting_frame(sim_.object_spec(object).shape, sim_.object_pose(object));
  // Every grasp puts the TCP inside the object's extents.
  if (beyond_reach(arm, base, obj.translation(), 0.5 * shape.size.norm())) return std::nullopt;
  GraspOptions go;
  go.pregrasp_distance = params_.pregrasp_distance;
  const Eigen::Vector3d to_robot =
      obj.inverse() * Eigen::Vector3d(base.x, base.y, obj.translation().z());
  if (to_robot.head<2>().norm() > 1e-6) go.robot_side = to_robot.head<2>().normalized();
  const std::vector<Grasp> candidates = grasp_candidates(shape, go);
  const std::vector<double>& current = sim_.joint_positions(sim_.robot().arm(arm).name);
  // The grasp configuration may touch the object and the floor, as the Pick's move to it may
  // (arm_actions.cpp), but not the furniture the object stands on: a wrist that dips into the
  // table beside a side grasp passed here, then every move to it failed, and the Pick with it.
  const world::IgnoreSet at_object{object, world::kFloorName};
  const world::IgnoreSet near_object{object};
  // A bound per approach family, not over all candidates: a tall object lists its eight side
  // grasps first, and a bound over all of them never got to the top-down ones (an upright
  // cylinder that the arm can only take from above was "out of reach" from everywhere).
  constexpr int kTriesPerFamily = 6;
  int tried_top = 0;
  int tried_side = 0;
  std::size_t skipped = 0;
  for (const Grasp& g : candidates) {
    if (family == GraspFamily::TopDown && g.approach != GraspApproach::TopDown) continue;
    if (family == GraspFamily::Side && g.approach != GraspApproach::Side) continue;
    if (skipped++ < skip) continue;
    int& tried = g.approach == GraspApproach::TopDown ? tried_top : tried_side;
    if (++tried > kTriesPerFamily) continue;
    const Eigen::Isometry3d tcp = obj * g.object_T_tcp;
    const Eigen::Vector3d approach = tcp.linear().col(2);
    auto q_t = solve_ik(arm, base, tcp.translation(), approach, current);
    if (!q_t || !checker_.arm_config_free(arm, base, *q_t, at_object)) continue;
    const Eigen::Isometry3d pre = obj * g.object_T_pregrasp;
    auto q_a = solve_ik(arm, base, pre.translation(), approach, *q_t);
    if (!q_a || !checker_.arm_config_free(arm, base, *q_a, near_object)) continue;
    const Eigen::Vector3d lift = tcp.translation() + Eigen::Vector3d(0, 0, params_.lift_height);
    auto q_r = solve_ik(arm, base, lift, approach, *q_t);
    if (!q_r || !checker_.arm_config_free(arm, base, *q_r, near_object)) continue;
    return ReachPlan{arm, std::move(*q_a), std::move(*q_t), std::move(*q_r)};
  }
  return std::nullopt;
}

std::optional<ReachPlan> ManipulationContext::plan_release(std::size_t arm,
                                                           const Eigen::Vector3d& centre,
                                                           const world::Pose2& base) {
  const std::string& arm_name = sim_.robot().arm(arm).name;
  const auto held = sim_.held_object(arm_name);
  const std::vector<double>& current = sim_.joint_positions(arm_name);
  Eigen::Vector3d approach(0, 0, -1);
  double along = 0.0;  // TCP → object centre, along the approach
  double half_height = 0.0;
  bool gripper_points_up = false;
  if (held) {
    // The object must end upright: the approach makes the same angle with the world's up as
    // the TCP's approach axis makes with the object's up now (180° for a top-down grasp: the
    // gripper comes down again; 90° for a side grasp: it comes in level, from the robot).
    const Eigen::Isometry3d tcp = motion_tcp(sim_.tcp_pose(arm_name));
    const Eigen::Isometry3d object = sim_.object_pose(*held);
    const Eigen::Isometry3d tcp_T_object = tcp.inverse() * object;
    // The object's axis that points most nearly up now is the one to put up again: the arm
    // carries an object as it took it, with the gripper pointing down or level.
    int k = 0;
    for (int i = 1; i < 3; ++i) {
      if (std::abs(object.linear()(2, i)) > std::abs(object.linear()(2, k))) k = i;
    }
    double sign = object.linear()(2, k) >= 0.0 ? 1.0 : -1.0;
    double cos_up = std::clamp(sign * tcp_T_object.linear().col(k).z(), -1.0, 1.0);
    gripper_points_up = tcp.linear().col(2).z() > kHighestReleaseApproach;  // approach axis
    if (gripper_points_up || cos_up > kHighestReleaseApproach) {
      // The arm points the gripper up now (a motion stopped short left it so): "up now" says
      // nothing about how the object rests, and may even need the gripper to come from below.
      // Put up the axis that a gripper pointing down holds up: the one most nearly along the
      // approach (for a cylinder only its own axis: lying, it rolls).
      const bool cylinder = sim_.object_spec(*held).shape.type == world::ShapeType::Cylinder;
      k = 2;
      for (int i = 0; i < 2 && !cylinder; ++i) {
        if (std::abs(tcp_T_object.linear()(2, i)) > std::abs(tcp_T_object.linear()(2, k))) k = i;
      }
      sign = tcp_T_object.linear()(2, k) > 0.0 ? -1.0 : 1.0;
      cos_up = std::clamp(sign * tcp_T_object.linear().col(k).z(), -1.0, 0.0);
    }
    // Level in the vertical plane through the arm's first (yaw) joint, the only plane a
    // yaw-then-pitch arm can tilt its approach in; the plane through the base's centre misses
    // it by the shoulder's offset, which IK's 0.05 rad approach tolerance does not forgive.
    const Eigen::Vector2d shoulder =
        sim_.robot().fk(arm_name, current, base).link_poses.front().translation().head<2>();
    Eigen::Vector2d toward = centre.head<2>() - shoulder;
    toward = toward.norm() > 1e-6 ? toward.normalized()
                                  : Eigen::Vector2d(std::cos(base.theta), std::sin(base.theta));
    const double level = std::sqrt(1.0 - cos_up * cos_up);
    approach = Eigen::Vector3d(level * toward.x(), level * toward.y(), cos_up).normalized();
    along = tcp_T_object.translation().z();
    half_height = 0.5 * sim_.object_spec(*held).shape.height();
  }
  const Eigen::Vector3d target = centre - approach * along;
  if (beyond_reach(arm, base, target, 0.0)) return std::nullopt;
  world::IgnoreSet at_target = support_of(sim_, centre - Eigen::Vector3d(0, 0, half_height));
  auto q_t = solve_ik(arm, base, target, approach, current);
  if ((!q_t || !checker_.arm_config_free(arm, base, *q_t, at_target)) && gripper_points_up) {
    // Solved from where the arm is (raised, by a motion stopped short), IK may fold it into
    // the robot; solve once more from the travel pose, where the arm carries objects.
    q_t = solve_ik(arm, base, target, approach, checker_.travel_joints(arm));
  }
  if (!q_t || !checker_.arm_config_free(arm, base, *q_t, at_target)) return std::nullopt;
  auto q_a = solve_ik(arm, base, target - approach * params_.pregrasp_distance, approach, *q_t);
  if (!q_a || !checker_.arm_config_free(arm, base, *q_a, {})) return std::nullopt;
  auto q_r =
      solve_ik(arm, base, target + Eigen::Vector3d(0, 0, params_.lift_height), approach, *q_t);
  if (!q_r) return std::nullopt;
  return ReachPlan{arm, std::move(*q_a), std::move(*q_t), std::move(*q_r)};
}

bool ManipulationContext::reachable(std::string_view arm_name, std::string_view place) {
  const auto arm = arm_index(arm_name);
  if (!arm || sim_.arm_broken(arm_name)) return false;
  const auto point = place_point(place);
  if (!point) return false;
  const world::Pose2 base = sim_.base_pose();
  if (std::hypot(point->x() - base.x, point->y() - base.y) >
      sim_.robot().arm(*arm).reach + params_.base_goal_max_radius * 0.5) {
    return false;  // too far for any IK to succeed: skip the solver
  }
  std::string key = reach_key(arm_name, place);
  if (failures_here(key) >= kFailuresRefutingReach) return false;
  const auto held = sim_.held_object(arm_name);
  const bool is_object = sim_.object_exists(place);
  const bool every_family = is_object && bound_for_every_grasp_family(*arm, place, *point);
  key += "|" + held.value_or("") + (every_family ? "|every family" : "");
  // A mover that has moved since may have left the arm's way (or come into it).
  if (auto it = reach_cache_.find(key);
      it != reach_cache_.end() && near_pose(it->second.base, base) &&
      (it->second.target - *point).norm() < 1e-3 && movers_still(sim_, it->second.movers)) {
    return it->second.reachable;
  }
  bool ok = false;
  if (every_family) {
    ok = !held && plan_grasp(*arm, place, base, GraspFamily::TopDown).has_value() &&
         plan_grasp(*arm, place, base, GraspFamily::Side).has_value();
  } else if (is_object) {
    ok = !held && plan_grasp(*arm, place, base).has_value();
  } else if (const Place* p = places_.find(place);
             p != nullptr && p->kind == PlaceKind::Placement) {
    ok = plan_release(*arm, *point, base).has_value();
  } else {
    ok = plan_release(*arm, *point + Eigen::Vector3d(0, 0, 0.1), base).has_value();
  }
  reach_cache_.insert_or_assign(std::move(key),
                                ReachCacheEntry{base, *point, ok, mover_positions(sim_)});
  return ok;
}

bool ManipulationContext::bound_for_every_grasp_family(std::size_t arm, std::string_view place,
                                                       const Eigen::Vector3d& point) const {
  const Route* r = route(place);
  return r != nullptr && r->every_grasp_family_arm == arm &&
         (point - r->target).norm() <= Route::kTargetMoved &&
         world::planar_distance(sim_.base_pose(), r->goal) > Route::kAtGoal;
}

void ManipulationContext::note_failed_reach(std::string_view arm, std::string_view place) {
  note_failure_here(reach_key(arm, place));
}

void ManipulationContext::note_failed_put_down(std::string_view object) {
  note_failure_here(put_down_key(object));
}

bool ManipulationContext::put_down_refuted_here(std::string_view object) const {
  return failures_here(put_down_key(object)) >= kFailuresRefutingPutDown;
}

void ManipulationContext::note_failure_here(const std::string& key) {
  auto& failures = failures_by_pose_[key];
  const world::Pose2 base = sim_.base_pose();
  for (PoseFailures& f : failures) {
    if (near_pose(f.base, base)) {
      ++f.count;
      return;
    }
  }
  failures.push_back({base, 1});
}

int ManipulationContext::failures_here(std::string_view key) const {
  const auto it = failures_by_pose_.find(key);
  if (it == failures_by_pose_.end()) return 0;
  const world::Pose2 base = sim_.base_pose();
  for (const PoseFailures& f : it->second) {
    if (near_pose(f.base, base)) return f.count;
  }
  return 0;
}

bool ManipulationContext::bind_route(std::size_t arm, const std::string& place,
                                     std::string* why_not) {
  const auto point = place_point(place);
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
  auto route = plan_route(goals.poses.front(), place_bodies(place));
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
    auto other_route = plan_route(other.poses.front(), place_bodies(place));
    if (!other_route || route_passes_release(*other_route, arm, *point)) continue;
    goals = std::move(other);
    route = std::move(other_route);
  }
  route->target = *point;
  if (goals.every_grasp_family) route->every_grasp_family_arm = arm;
  set_route(place, std::move(*route));
  return true;
}

bool ManipulationContext::route_passes_release(const Route& route, std::size_t arm,
                                               const Eigen::Vector3d& point) const {
  const auto held = sim_.held_object(sim_.robot().arm(arm).name);
  if (!held || route.path.size() < 2) return false;
  const double clearance = footprint_radius(sim_.robot(), checker_.travel_configuration()) +
                           object_reach(sim_.object_spec(*held).shape);
  const world::Pose2 at{point.x(), point.y(), 0.0};
  // Nearer than the goal itself is, by a margin that the goal's own approach (its last segment
  // ending there) never makes up: the drive goes past the point, not up to it.
  constexpr double kPastTheGoal = 0.05;  // metres
  const double to_goal = std::hypot(route.goal.x - at.x, route.goal.y - at.y);
  const double nearest = std::min(clearance, to_goal - kPastTheGoal);
  for (std::size_t i = 0; i + 1 < route.path.size(); ++i) {
    if (world::distance_to_segment(at, route.path[i], route.path[i + 1]) < nearest) return true;
  }
  return false;
}

BaseGoals ManipulationContext::sample_base_poses(std::size_t arm, std::string_view place,
                                                 std::size_t count) {
  const auto point = place_point(place);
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
      plan = plan_release(arm, *point, base);
    } else if (!every_family) {
      plan = plan_grasp(arm, place, base);
    } else if ((plan = plan_grasp(arm, place, base, GraspFamily::TopDown))) {
      if (!plan_grasp(arm, place, base, GraspFamily::Side)) plan.reset();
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

bool ManipulationContext::ignore_movable_objects(std::string_view place,
                                                 world::IgnoreSet& ignore) const {
  const world::IgnoreSet own = place_bodies(place);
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

std::vector<std::vector<double>> ManipulationContext::arm_path(std::size_t arm,
                                                               std::span<const double> from,
                                                               std::span<const double> to,
                                                               const world::IgnoreSet& ignore,
                                                               std::string* why_not) {
  const world::Pose2 base = sim_.base_pose();
  double longest = 0.0;
  for (std::size_t i = 0; i < from.size(); ++i)
    longest = std::max(longest, std::abs(to[i] - from[i]));
  // The world's arm controller checks every control step (`arm_joint_speed / step_hz` on the
  // leading joint, 5 mrad), so a path checked more coarsely can graze a link between two of
  // the planner's checks and be stopped there: at 10 mrad, a left gripper's approach grazed
  // the right gripper (arm_resting_on_floor, seed 22, the baseline). Half a control step, as
  // routes are checked at half of path_clear's spacing.
  const double check_resolution =
      0.5 * params_.arm_joint_speed / sim_.spec().physics.step_hz;  // radians
  const int steps = std::max(1, static_cast<int>(std::ceil(longest / check_resolution)));
  std::vector<double> q(from.size());
  bool straight = true;
  for (int s = 1; s <= steps && straight; ++s) {
    const double f = static_cast<double>(s) / steps;
    for (std::size_t i = 0; i < q.size(); ++i)
      q[i] = from[i] + f * (to[i] - from[i]);
    straight = checker_.arm_config_free(arm, base, q, ignore);
  }
  if (straight) {
    return {std::vector<double>(from.begin(), from.end()),
            std::vector<double>(to.begin(), to.end())};
  }
  Stopwatch sw;
  const PlanningMeter::Scope planning(meter_);
  PlanOptions options;
  options.time_budget = params_.motion_time_budget;
  options.search_checks = params_.motion_search_checks;
  options.seed = query_seeds_.next();
  options.resolution = check_resolution;
  ++meter_.stats().arm_plans;
  const ArmValidity valid = [&](std::span<const double> qq) {
    return checker_.arm_config_free(arm, base, qq, ignore);
  };
  ArmPlan plan = plan_arm_path(from, to, limits_of(sim_.robot().arm(arm)), valid, options);
  meter_.stats().planning_cpu_seconds += sw.cpu_seconds();
  if (!plan.success) {
    ++meter_.stats().failed_plans;
    if (plan.out_of_time) ++meter_.stats().timed_out_plans;
    if (why_not != nullptr) {
      world::ArmJoints q = sim_.joints();
      auto hit = [&](std::span<const double> at) {
        q[arm].assign(at.begin(), at.end());
        return sim_.collision_scene().arm_config_collision(arm, base, q, ignore);
      };
      if (auto h = hit(from)) {
        *why_not = "the arm's start configuration touches '" + *h + "'";
      } else if (auto g = hit(to)) {
        *why_not = "the arm's goal configuration touches '" + *g + "'";
      } else {
        *why_not = "no arm path found: " + plan.failure_reason;
      }
    }
    return {};
  }
  return std::move(plan.path);
}

}  // namespace pabt::planner::manipulation
