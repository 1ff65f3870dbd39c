#pragma once

// Checks of a scene's geometry that need no simulation: what would make a run fail, or make
// it a different scene than the file says, found before anything runs. Each is conservative
// (it refuses only what cannot be meant), so a scene it passes may still be hard.

#include <optional>
#include <string>

#include "world/robot_model.hpp"
#include "world/scene_spec.hpp"

namespace pabt::world {

/// A problem with one named part of the scene. `subject` is the object, furniture or region
/// name the message is about, or "robot.start".
struct SceneProblem {
  std::string subject;
  std::string message;
};

/// Resting objects' bottoms may be this far (metres) below or above their support.
inline constexpr double kSupportTolerance = 0.02;

/// The first of, in this order:
/// * the robot at its start pose and start joints touching furniture;
/// * an object (not held at the start) reaching below the floor, overlapping furniture by
///   more than kSupportTolerance, or floating: its bottom more than kSupportTolerance above
///   the floor and above every top of furniture or another object beneath its centre;
/// * a region whose bottom is higher than any arm's TCP can be (the top of its workspace
///   ball, `ArmModel::workspace_radius`, whatever the base pose) plus the largest object's
///   height: nothing can be placed there.
/// Nothing when the scene passes. Assumes `validate_scene` passed (names, positive sizes).
std::optional<SceneProblem> find_geometry_problem(const SceneSpec& spec, const RobotModel& robot);

}  // namespace pabt::world
