#include "planner/manipulation/robot_checker.hpp"

namespace pabt::planner::manipulation {

RobotChecker::RobotChecker(world::Simulation& sim, const DomainParams& params, PlanningMeter& meter)
    : sim_(sim), params_(params), meter_(meter), travel_joints_(sim.joints()) {}

world::ArmJoints RobotChecker::travel_configuration() const {
  world::ArmJoints q = travel_joints_;
  bool any_broken = false;
  for (std::size_t a = 0; a < q.size(); ++a) {
    if (!sim_.arm_broken(sim_.robot().arm(a).name)) continue;
    q[a] = sim_.joints()[a];
    any_broken = true;
  }
  // A broken arm stopped wherever it was, perhaps across the space where another arm tucks,
  // or where the object that arm holds sits when it tucks: that arm could then never tuck for
  // a drive, and no route would be free for a robot that touches itself. It turns away on its
  // first joint instead, by as little as clears the broken arm.
  if (!any_broken || !sim_.collision_scene().self_collision(q)) return q;
  for (std::size_t a = 0; a < q.size(); ++a) {
    if (sim_.arm_broken(sim_.robot().arm(a).name)) continue;
    if (auto turned = turned_clear_of_the_robot(a, q)) return *std::move(turned);
  }
  return q;
}

std::optional<world::ArmJoints> RobotChecker::turned_clear_of_the_robot(
    std::size_t arm, const world::ArmJoints& q) const {
  // Steps of `DomainParams::travel_turn_step`. Away from the robot's centre line first (for a first
  // joint about the vertical, as on pabt's robots: the side the shoulder sits on), then towards it.
  // The joint turned is the first that turns (a torso lift before it slides).
  const double step = params_.travel_turn_step;
  const world::ArmModel& model = sim_.robot().arm(arm);
  std::size_t turning = 0;
  while (turning + 1 < model.dof() && model.joints[turning].type == world::JointType::Prismatic)
    ++turning;
  const world::JointModel& first = model.joints[turning];
  const double outward = model.workspace_centre.y() >= 0.0 ? 1.0 : -1.0;
  const double start = q[arm][turning];
  world::ArmJoints candidate = q;
  for (int k = 1; k * step <= first.upper - first.lower; ++k) {
    for (const double sign : {outward, -outward}) {
      const double turn = start + sign * k * step;
      if (turn < first.lower || turn > first.upper) continue;
      candidate[arm][turning] = turn;
      if (!sim_.collision_scene().self_collision(candidate)) return candidate;
    }
  }
  return std::nullopt;
}

bool RobotChecker::arm_config_free(std::size_t arm, const world::Pose2& base,
                                   std::span<const double> q, const world::IgnoreSet& ignore) {
  meter_.count_collision_check();
  world::ArmJoints all = sim_.joints();
  all[arm].assign(q.begin(), q.end());
  if (movers_ignored_ == 0)
    return !sim_.collision_scene().arm_config_collision(arm, base, all, ignore);
  world::IgnoreSet without_movers = ignore;
  without_movers.add(world::BodyCategory::Mover);
  return !sim_.collision_scene().arm_config_collision(arm, base, all, without_movers);
}

bool RobotChecker::robot_free(const world::Pose2& base, const world::ArmJoints& q,
                              const world::IgnoreSet& ignore) {
  meter_.count_collision_check();
  // Held objects move with their grippers in this query (world/collision_scene.hpp).
  return sim_.collision_scene().robot_config_free(base, q, ignore);
}

bool RobotChecker::base_pose_free(const world::Pose2& pose, const world::IgnoreSet& ignore) {
  meter_.count_collision_check();
  return sim_.collision_scene().base_pose_free(pose, ignore);
}

}  // namespace pabt::planner::manipulation
