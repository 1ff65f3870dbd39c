#pragma once

// The joints an arm starts at when the scenario gives none (`robot.arm_start`).

#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "world/robot_model.hpp"

namespace pabt::world {

/// Whether the robot at joints `q` touches itself (CollisionScene::self_collision, which the
/// simulation has and the robot model does not).
using SelfCollides = std::function<bool(const ArmJoints& q)>;

/// A tucked configuration for `arm`, the other arms at `q`'s: of the joint positions within
/// the limits (zero first, then 3 000 seeded samples, then a few rounds of coordinate descent
/// from the best), the one whose links (those the arm's joints move) keep nearest over the base
/// (the smallest planar radius of their collision geometry around the base's origin), free of
/// the robot itself and clear of the floor (every part of them above 1 cm). Zero, clamped to
/// the limits, when nothing is found.
///
/// Why: the arms tuck to where they start before every drive (the travel configuration), and a
/// URDF's zero stretches a typical arm out level in front of the base: a user who leaves
/// `arm_start` out would see the robot drive with its arm out, sweep twice the room it needs,
/// and the reach it planned from one seed fail from another. A roboticist expects the robot
/// to travel folded, as a MoveIt SRDF's "tucked" state does; this finds one for any arm.
/// Deterministic: the same robot gets the same answer.
std::vector<double> default_tuck(const RobotModel& robot, std::size_t arm, const ArmJoints& q,
                                 const SelfCollides& self_collides);

/// The robot's joints at the start: `arm_start`'s for the arms it names (clamped to the
/// limits), `default_tuck` for the others, in the robot's arm order.
ArmJoints start_joints(const RobotModel& robot,
                       const std::vector<std::pair<std::string, std::vector<double>>>& arm_start,
                       const SelfCollides& self_collides);

}  // namespace pabt::world
