#pragma once

// What `pabt run` would refuse when it builds the world, found while the file is validated and
// reported at the place in the file: the world's own checks (world::validate_scene: an
// arm_start of the wrong length, ...) and its geometry (world::find_geometry_problem: the
// robot starting in furniture, an object inside furniture or floating, a region out of
// reach by height) and the reach of what the goals name from a collision-free base pose
// (find_reach_problem, executive/reach_check.hpp).

#include "executive/scenario.hpp"
#include "world/robot_model.hpp"

namespace pabt::executive {

/// Throws ScenarioError at the place the problem is written: the definition of the part the
/// message names, the robot's `start:` or `arm_start:` entry, or the robot's `urdf:`.
void check_scene(const Scenario& s, const world::RobotModel& robot);

}  // namespace pabt::executive
