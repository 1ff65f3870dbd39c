#include "planner/manipulation/back_off.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "planner/manipulation/base_actions.hpp"

namespace pabt::planner::manipulation {

namespace {

// Directions of the moves, relative to the base's heading (radians), in the order tried at
// each distance: away from what the arm reaches for in front of the robot first.
constexpr std::array<double, 5> kDirections{std::numbers::pi, 0.75 * std::numbers::pi,
                                            -0.75 * std::numbers::pi, 0.5 * std::numbers::pi,
                                            -0.5 * std::numbers::pi};

}  // namespace

std::optional<world::Pose2> back_off_pose(ManipulationContext& ctx, std::size_t arm) {
  world::Simulation& sim = ctx.sim();
  const world::CollisionScene& scene = sim.collision_scene();
  const world::Pose2 here = sim.base_pose();
  world::ArmJoints tucked = sim.joints();
  tucked[arm] = ctx.checker().travel_configuration()[arm];
  if (!scene.arm_config_collision(arm, here, tucked)) return std::nullopt;
  // What the robot touches now may be touched while moving away from it, as the base
  // controller allows (world/simulation_control.cpp, new_obstacle).
  world::IgnoreSet touching;
  touching.add(world::BodyCategory::Mover);
  for (int guard = 0; guard < 8; ++guard) {
    const auto hit = scene.robot_config_collision(here, sim.joints(), touching);
    if (!hit) break;
    touching.add(*hit);
  }
  const auto& floor = sim.spec().physics;
  const int moves = static_cast<int>(std::round(kBackOffReach / kBackOffStep));
  for (int k = 1; k <= moves; ++k) {
    const double d = k * kBackOffStep;
    for (const double direction : kDirections) {
      const double a = here.theta + direction;
      const world::Pose2 to{here.x + d * std::cos(a), here.y + d * std::sin(a), here.theta};
      if (to.x < floor.floor_min.x() || to.y < floor.floor_min.y() || to.x > floor.floor_max.x() ||
          to.y > floor.floor_max.y()) {
        continue;
      }
      if (scene.arm_config_collision(arm, to, tucked)) continue;
      const std::array<world::Pose2, 2> path{here, to};
      if (scene.first_base_path_blocker(path, sim.joints(), touching,
                                        ctx.params().route_sweep_resolution))
        continue;
      return to;
    }
  }
  return std::nullopt;
}

namespace {

// The base controller's spacing: 2 mm and a few milliradians per step at the defaults; checked
// finer than that, so that a pose the controller refuses is found.
constexpr double kControllerResolution = 0.001;  // metres
// How much of the path's start is checked at that spacing: the contact is at its first step.
constexpr double kStartLength = 0.03;  // metres
constexpr double kStartTurn = 0.1;     // radians

// `path`'s start up to kStartLength of travel or kStartTurn of turning, from `from`.
std::array<world::Pose2, 2> start_of(const world::Pose2& from, const world::Pose2& next) {
  const double d = world::planar_distance(from, next);
  const double turn = std::abs(world::wrap_angle(next.theta - from.theta));
  const double f = 1.0 / std::max({1.0, d / kStartLength, turn / kStartTurn});
  return {from, world::interpolate(from, next, f)};
}

}  // namespace

std::optional<world::Pose2> unstick_pose(ManipulationContext& ctx,
                                         std::span<const world::Pose2> path) {
  if (path.size() < 2) return std::nullopt;
  world::Simulation& sim = ctx.sim();
  const world::CollisionScene& scene = sim.collision_scene();
  const world::Pose2 here = sim.base_pose();
  // As the controller judges a step: what the robot touches now does not stop it.
  world::IgnoreSet touching;
  for (int guard = 0; guard < 8; ++guard) {
    const auto hit = scene.robot_config_collision(here, sim.joints(), touching);
    if (!hit) break;
    touching.add(*hit);
  }
  const auto blocked_from = [&](const world::Pose2& from) {
    const auto start = start_of(from, path[1]);
    return scene.first_base_path_blocker(start, sim.joints(), touching, kControllerResolution)
        .has_value();
  };
  if (!blocked_from(here)) return std::nullopt;
  constexpr int kDirections = 8;
  for (double d = 0.02; d <= 0.1 + 1e-9; d += 0.02) {
    for (int k = 0; k < kDirections; ++k) {
      const double a = here.theta + 2.0 * std::numbers::pi * k / kDirections;
      const world::Pose2 to{here.x + d * std::cos(a), here.y + d * std::sin(a), here.theta};
      const std::array<world::Pose2, 2> move{here, to};
      if (scene.first_base_path_blocker(move, sim.joints(), touching, kControllerResolution))
        continue;
      if (blocked_from(to)) continue;
      return to;
    }
  }
  return std::nullopt;
}

WorldAction::Step back_off_for_tuck(ManipulationContext& ctx, std::size_t arm) {
  return [&ctx, arm] {
    const auto to = back_off_pose(ctx, arm);
    if (!to) return WorldAction::StepResult::done();
    return drive(ctx, {ctx.sim().base_pose(), *to});
  };
}

}  // namespace pabt::planner::manipulation
