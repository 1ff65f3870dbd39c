#include "planner/manipulation/reach_planner.hpp"

#include <algorithm>
#include <cmath>

#include "planner/manipulation/mover_checks.hpp"
#include "planner/manipulation/place_geometry.hpp"
#include "planner/motion/arm_planner.hpp"
#include "planner/motion/ik_solver.hpp"
#include "planner/sampling/grasp_sampler.hpp"
#include "planner/sampling/release_approach.hpp"
#include "planner/stopwatch.hpp"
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

// What the failed put-down searches of an object are counted under (no place is named so).
std::string put_down_key(std::string_view object) {
  return "put-down|" + std::string(object);
}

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

ReachPlanner::ReachPlanner(world::Simulation& sim, const DomainParams& params,
                           const PlaceRegistry& places, RobotChecker& checker, PlanningMeter& meter,
                           QuerySeeds& seeds, const RouteBook& routes)
    : sim_(sim),
      params_(params),
      places_(places),
      checker_(checker),
      meter_(meter),
      query_seeds_(seeds),
      routes_(routes) {}

std::optional<std::vector<double>> ReachPlanner::solve_ik(std::size_t arm, const world::Pose2& base,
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

bool ReachPlanner::beyond_reach(std::size_t arm, const world::Pose2& base,
                                const Eigen::Vector3d& point, double slack) const {
  const world::RobotModel& model = sim_.robot();
  return (model.workspace_centre(arm, base) - point).norm() >
         model.arm(arm).workspace_radius + slack;
}

std::optional<ReachPlan> ReachPlanner::plan_grasp(std::size_t arm, std::string_view object,
                                                  const world::Pose2& base, GraspFamily family,
                                                  std::size_t skip) {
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
  // A bound per approach family, not over all candidates (`DomainParams::grasp_tries_per_family`):
  // an upright cylinder that the arm can only take from above must get to its top-down grasps.
  int tried_top = 0;
  int tried_side = 0;
  std::size_t skipped = 0;
  for (const Grasp& g : candidates) {
    if (family == GraspFamily::TopDown && g.approach != GraspApproach::TopDown) continue;
    if (family == GraspFamily::Side && g.approach != GraspApproach::Side) continue;
    if (skipped++ < skip) continue;
    int& tried = g.approach == GraspApproach::TopDown ? tried_top : tried_side;
    if (++tried > params_.grasp_tries_per_family) continue;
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

std::optional<ReachPlan> ReachPlanner::plan_release(std::size_t arm, const Eigen::Vector3d& centre,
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
    const ReleaseApproach a = release_approach(
        {.tcp = motion_tcp(sim_.tcp_pose(arm_name)),
         .object = sim_.object_pose(*held),
         .rolls_when_lying = sim_.object_spec(*held).shape.type == world::ShapeType::Cylinder,
         .shoulder =
             sim_.robot().fk(arm_name, current, base).link_poses.front().translation().head<2>(),
         .centre = centre,
         .base_heading = base.theta,
         .highest_approach = params_.highest_release_approach});
    approach = a.approach;
    along = a.along;
    gripper_points_up = a.gripper_points_up;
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

bool ReachPlanner::reachable(std::string_view arm_name, std::string_view place) {
  const auto arm = sim_.robot().find_arm(arm_name);
  if (!arm || sim_.arm_broken(arm_name)) return false;
  const auto point = place_point(sim_, places_, place);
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

bool ReachPlanner::bound_for_every_grasp_family(std::size_t arm, std::string_view place,
                                                const Eigen::Vector3d& point) const {
  const Route* r = routes_.route(place);
  return r != nullptr && r->every_grasp_family_arm == arm &&
         (point - r->target).norm() <= Route::kTargetMoved &&
         world::planar_distance(sim_.base_pose(), r->goal) > Route::kAtGoal;
}

void ReachPlanner::note_failed_reach(std::string_view arm, std::string_view place) {
  note_failure_here(reach_key(arm, place));
}

void ReachPlanner::note_failed_put_down(std::string_view object) {
  note_failure_here(put_down_key(object));
}

bool ReachPlanner::put_down_refuted_here(std::string_view object) const {
  return failures_here(put_down_key(object)) >= kFailuresRefutingPutDown;
}

void ReachPlanner::note_failure_here(const std::string& key) {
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

int ReachPlanner::failures_here(std::string_view key) const {
  const auto it = failures_by_pose_.find(key);
  if (it == failures_by_pose_.end()) return 0;
  const world::Pose2 base = sim_.base_pose();
  for (const PoseFailures& f : it->second) {
    if (near_pose(f.base, base)) return f.count;
  }
  return 0;
}

std::vector<std::vector<double>> ReachPlanner::arm_path(std::size_t arm,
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
