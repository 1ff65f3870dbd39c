#include "planner/manipulation/back_off.hpp"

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

WorldAction::Step back_off_for_tuck(ManipulationContext& ctx, std::size_t arm) {
  return [&ctx, arm] {
    const auto to = back_off_pose(ctx, arm);
    if (!to) return WorldAction::StepResult::done();
    return drive(ctx, {ctx.sim().base_pose(), *to});
  };
}

}  // namespace pabt::planner::manipulation
