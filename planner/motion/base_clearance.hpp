#pragma once

#include <array>
#include <utility>

#include "planner/motion/callbacks.hpp"
#include "world/pose.hpp"

namespace pabt::planner {

/// A base validity that also asks for clearance: `valid` must hold at the pose and at the pose
/// shifted by `margin` metres along x and y both ways, and turned both ways by the angle that
/// moves a point `radius` metres from the base's centre (its farthest corner) by `margin`.
///
/// Why: a base planner checks its motions at discrete poses (`PlanOptions::resolution`), and
/// the base controller refuses any step into a body. A route that passes a doorway's edge or a
/// table's corner with no clearance can graze it between two checks, and the drive then stops
/// against it. Poses with clearance on every side keep such a contact out of the gaps.
inline BaseValidity with_clearance(BaseValidity valid, double margin, double radius) {
  const double turn = radius > 0.0 ? margin / radius : 0.0;
  return [valid = std::move(valid), margin, turn](const world::Pose2& p) {
    if (!valid(p)) return false;
    const std::array<world::Pose2, 6> around{
        world::Pose2{p.x + margin, p.y, p.theta},
        world::Pose2{p.x - margin, p.y, p.theta},
        world::Pose2{p.x, p.y + margin, p.theta},
        world::Pose2{p.x, p.y - margin, p.theta},
        world::Pose2{p.x, p.y, world::wrap_angle(p.theta + turn)},
        world::Pose2{p.x, p.y, world::wrap_angle(p.theta - turn)}};
    for (const world::Pose2& q : around)
      if (!valid(q)) return false;
    return true;
  };
}

}  // namespace pabt::planner
