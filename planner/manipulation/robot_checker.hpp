#pragma once

// The whole-robot validity checks of the manipulation domain (OMPL's `StateValidityChecker`
// role): whether an arm, the robot or its base hits something, through the world's FCL scene,
// and what the robot looks like while it drives. Its own owner so that the planners of the
// domain (route_book.hpp, reach_planner.hpp) ask one narrow interface and know nothing of the
// scene, and so that every check is counted by the planning-work meter in one place.

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "planner/manipulation/domain_params.hpp"
#include "planner/manipulation/planning_meter.hpp"
#include "world/collision_scene.hpp"
#include "world/pose.hpp"
#include "world/simulation.hpp"

namespace pabt::planner::manipulation {

/// Checks robot configurations against the world now. Single threaded, like the executive.
class RobotChecker {
 public:
  RobotChecker(world::Simulation& sim, const DomainParams& params, PlanningMeter& meter);

  /// While one lives, the arm checks (`arm_config_free`, and so the reach tests of
  /// `ReachPlanner::plan_grasp` and `ReachPlanner::plan_release`) leave movers out: for
  /// sampling what stays valid after a mover has passed. Scopes nest.
  class MoversIgnored {
   public:
    explicit MoversIgnored(RobotChecker& checker) : checker_(checker) {
      ++checker_.movers_ignored_;
    }
    ~MoversIgnored() { --checker_.movers_ignored_; }
    MoversIgnored(const MoversIgnored&) = delete;
    MoversIgnored& operator=(const MoversIgnored&) = delete;

   private:
    RobotChecker& checker_;
  };

  /// What the robot looks like while it drives: every working arm in its travel
  /// configuration (its start configuration: the base actions tuck the arms first), a broken
  /// arm where it stopped. When the broken arm is in the way of another arm's travel
  /// configuration (or of what that arm holds), that arm travels turned away from it on its
  /// first joint. Base poses and routes are checked with it, and arms tuck to it.
  world::ArmJoints travel_configuration() const;
  /// Arm `arm`'s travel joints (its start configuration), broken or not.
  const std::vector<double>& travel_joints(std::size_t arm) const { return travel_joints_[arm]; }

  /// Arm `arm` at `q`, on the base at `base`, hits nothing apart from `ignore`: neither the
  /// world nor the rest of the robot (the other arms as they are now). What the base and the
  /// other arms touch is not its business: they do not move with this arm, and an arm halted
  /// on the floor must not keep another from moving.
  bool arm_config_free(std::size_t arm, const world::Pose2& base, std::span<const double> q,
                       const world::IgnoreSet& ignore);
  /// The robot at `base` with joints `q` hits nothing apart from `ignore` (and what it holds).
  bool robot_free(const world::Pose2& base, const world::ArmJoints& q,
                  const world::IgnoreSet& ignore);
  /// The base alone at `pose` hits nothing apart from `ignore`.
  bool base_pose_free(const world::Pose2& pose, const world::IgnoreSet& ignore);

 private:
  /// `q` with arm `arm` turned on its first joint, by the smallest multiple of
  /// `DomainParams::travel_turn_step` within
  /// its limits, until the robot no longer touches itself; nullopt when no turn clears it.
  std::optional<world::ArmJoints> turned_clear_of_the_robot(std::size_t arm,
                                                            const world::ArmJoints& q) const;

  world::Simulation& sim_;
  const DomainParams& params_;
  PlanningMeter& meter_;
  world::ArmJoints travel_joints_;
  int movers_ignored_ = 0;  ///< open `MoversIgnored` scopes
};

}  // namespace pabt::planner::manipulation
