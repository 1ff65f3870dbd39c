#pragma once

// The reach check of `pabt validate`: whether the robot can reach, from some collision-free
// base pose, what its goals ask it to move and where. Height alone (world::find_geometry_problem)
// misses an object at the back of a deep bench against a wall: the base cannot get near
// enough, and every run fails at its first MoveTo.

#include <optional>

#include "executive/scenario.hpp"
#include "world/scene_geometry_check.hpp"

namespace pabt::executive {

/// Base pose candidates drawn per object or region point (the domain draws
/// `DomainParams::base_pose_tries` when it binds a MoveTo; validation looks harder, so that
/// what it refuses the run would not find either).
inline constexpr int kReachCheckTries = 300;

/// The first object or region named by an `in_region`, `holding` or `reachable` goal that no
/// working arm reaches from any collision-free base pose, with the domain's own base-pose
/// sampler, grasp planner and IK (planner::manipulation::ManipulationContext) on the scene's
/// furniture alone (objects can be moved out of the way; movers pass). An object must be
/// grasped; a region reached above its centre or one of four points around it. Deterministic
/// (a fixed sampler seed) and bounded (`kReachCheckTries` per object or point). Nothing when
/// every one is reached. Assumes `check_scene`'s other checks passed.
std::optional<world::SceneProblem> find_reach_problem(const Scenario& s);

}  // namespace pabt::executive
