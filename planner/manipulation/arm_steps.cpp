#include "planner/manipulation/arm_steps.hpp"

#include <cmath>

namespace pabt::planner::manipulation::arm_steps {

namespace {
const std::string& arm_name(ManipulationContext& ctx, std::size_t arm) {
  return ctx.sim().robot().arm(arm).name;
}
}  // namespace

WorldAction::Step move_to(ManipulationContext& ctx, std::size_t arm,
                          std::function<std::vector<double>()> target, world::IgnoreSet ignore) {
  return [&ctx, arm, target = std::move(target), ignore = std::move(ignore)] {
    const std::vector<double> goal = target();
    const std::vector<double> from = ctx.sim().joint_positions(arm_name(ctx, arm));
    double longest = 0.0;
    for (std::size_t i = 0; i < from.size(); ++i)
      longest = std::max(longest, std::abs(goal[i] - from[i]));
    if (longest < 1e-3) return WorldAction::StepResult::done();
    std::string why;
    std::vector<std::vector<double>> path = ctx.reach().arm_path(arm, from, goal, ignore, &why);
    if (path.empty()) {
      return WorldAction::StepResult::fail("'" + arm_name(ctx, arm) + "' cannot move: " + why);
    }
    path.erase(path.begin());  // the arm is there already
    return WorldAction::StepResult::issued(ctx.sim().follow_arm_path(
        arm_name(ctx, arm), std::move(path), ctx.params().arm_joint_speed));
  };
}

WorldAction::Step lift_clear(ManipulationContext& ctx, std::size_t arm) {
  return [&ctx, arm] {
    world::Simulation& sim = ctx.sim();
    const std::string& name = arm_name(ctx, arm);
    // What the arm touches now (an action halted at its grasp leaves the gripper on the floor
    // or the table): those bodies may be touched while lifting away from them. Only this
    // arm's contacts: another arm resting on the floor is that arm's lift.
    world::IgnoreSet touching;
    bool touches = false;
    for (int guard = 0; guard < 4; ++guard) {
      const auto hit =
          sim.collision_scene().arm_config_collision(arm, sim.base_pose(), sim.joints(), touching);
      if (!hit) break;
      touching.add(*hit);
      touches = true;
    }
    if (!touches) return WorldAction::StepResult::done();
    const Eigen::Isometry3d tcp = sim.tcp_pose(name);
    const Eigen::Vector3d up = tcp.translation() + Eigen::Vector3d(0, 0, ctx.params().lift_height);
    const auto q = ctx.reach().solve_ik(arm, sim.base_pose(), up, tcp.linear().col(0),
                                        sim.joint_positions(name));
    if (!q) return WorldAction::StepResult::done();  // let the tuck try from here
    std::vector<std::vector<double>> path =
        ctx.reach().arm_path(arm, sim.joint_positions(name), *q, touching);
    if (path.size() < 2) return WorldAction::StepResult::done();
    path.erase(path.begin());
    return WorldAction::StepResult::issued(
        sim.follow_arm_path(name, std::move(path), ctx.params().arm_joint_speed));
  };
}

WorldAction::Step tuck(ManipulationContext& ctx, std::size_t arm) {
  return move_to(ctx, arm, [&ctx, arm] { return ctx.checker().travel_configuration()[arm]; }, {});
}

WorldAction::Step open_gripper(ManipulationContext& ctx, std::size_t arm) {
  return [&ctx, arm] {
    if (ctx.sim().gripper_opening(arm_name(ctx, arm)) > 0.99 &&
        !ctx.sim().held_object(arm_name(ctx, arm))) {
      return WorldAction::StepResult::done();
    }
    return WorldAction::StepResult::issued(ctx.sim().open_gripper(arm_name(ctx, arm)));
  };
}

WorldAction::Step close_gripper(ManipulationContext& ctx, std::size_t arm) {
  return [&ctx, arm] {
    return WorldAction::StepResult::issued(ctx.sim().close_gripper(arm_name(ctx, arm)));
  };
}

}  // namespace pabt::planner::manipulation::arm_steps
