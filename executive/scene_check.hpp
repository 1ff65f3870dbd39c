#pragma once

// What `pabt run` would refuse when it builds the world, found while the file is validated and
// reported at the place in the file: the world's own checks (world::validate_scene: an
// arm_start of the wrong length, ...) and its geometry (world::find_geometry_problem: the
// robot starting in furniture, an object inside furniture or floating, a region out of
// reach by height) and, for `pabt validate` only, the reach of what the goals name from a
// collision-free base pose (find_reach_problem, executive/reach_check.hpp).

#include "executive/scenario.hpp"
#include "world/robot_model.hpp"

namespace pabt::executive {

/// Which checks check_scene makes. The reach check samples base poses and solves IK for every
/// object and region the goals name (about 0.1 s a file, a tenth of a typical run): worth it
/// when a file is validated, not on every load of `run`, `batch` and `test`, whose first MoveTo
/// finds the same problem and names it.
enum class SceneChecks { Cheap, WithReach };

/// Throws ScenarioError at the place the problem is written: the definition of the part the
/// message names, the robot's `start:` or `arm_start:` entry, or the robot's `urdf:`.
void check_scene(const Scenario& s, const world::RobotModel& robot,
                 SceneChecks checks = SceneChecks::Cheap);

}  // namespace pabt::executive
