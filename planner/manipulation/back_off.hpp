#pragma once

#include <cstddef>
#include <optional>
#include <span>

#include "planner/manipulation/world_action.hpp"

namespace pabt::planner::manipulation {

/// Where the base can drive, straight and without turning, so that `arm` can tuck there: the
/// nearest of short moves (`kBackOffStep` to `kBackOffReach` metres; straight back first, then
/// back at an angle, then sideways) to a pose inside the floor at which the arm's travel
/// configuration (with what it holds) touches nothing, along which the robot as it is now (arms
/// out, held objects with them) runs into nothing it does not touch already, checked at the
/// base controller's own spacing. Nothing when the arm can tuck where the base stands, or when
/// no such move exists.
///
/// Why: an object lifted off near a table's edge hangs below the tucked gripper, in front of
/// the base; where the robot stood to grasp it, the tucked arm puts it back into the table, so
/// the tuck (and every drive, planned with the arms tucked) fails there however often it is
/// tried. Stepping back first is what a person does.
std::optional<world::Pose2> back_off_pose(ManipulationContext& ctx, std::size_t arm);

inline constexpr double kBackOffStep = 0.05;   ///< metres between the moves tried
inline constexpr double kBackOffReach = 0.40;  ///< metres, the longest move tried

/// The step that makes that move before `arm` tucks (done at once when none is needed or
/// none exists: the tuck then says what it touches).
WorldAction::Step back_off_for_tuck(ManipulationContext& ctx, std::size_t arm);

/// Where the base can drive, straight and without turning, before it starts along `path`
/// (from where it stands): when the first centimetres of `path`, stepped as the base
/// controller steps them, run into a body the robot does not touch now, the nearest short
/// move (2 to 10 cm, all round) along which the robot runs into nothing and from whose end
/// the way onto `path` is free at that spacing. Nothing when the start is free or no such
/// move exists.
///
/// Why: a drive stopped against a wall's end leaves the base within one controller step of
/// it. The planner checks routes at its own spacing and finds the first leg free, but the
/// controller's first step grazes the wall, and every route planned from there fails at once
/// the same way. Moving off the contact first is what the controller cannot do by itself.
std::optional<world::Pose2> unstick_pose(ManipulationContext& ctx,
                                         std::span<const world::Pose2> path);

}  // namespace pabt::planner::manipulation
