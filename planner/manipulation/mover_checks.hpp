#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "world/simulation.hpp"

namespace pabt::planner::manipulation {

/// The mover that stands over `point` (a placement's centre, an object to grasp): its body
/// overlaps the column the hand comes down through, `kPlaceColumnRadius` around the point and
/// from `kPlaceColumnBelow` under it to `kPlaceColumnAbove` over it. A cart parked over the
/// goal region blocks the place as surely as one on the route: no arm reaches through it, and
/// waiting for it is what clears it (tests/scenarios/robust/dock_cart.yaml). Nullopt when no
/// mover stands there.
std::optional<std::string> mover_over(world::Simulation& sim, const Eigen::Vector3d& point);
inline constexpr double kPlaceColumnRadius = 0.12;  ///< metres
inline constexpr double kPlaceColumnBelow = 0.05;   ///< metres
inline constexpr double kPlaceColumnAbove = 0.45;   ///< metres

/// Where every mover is now, in `Simulation::mover_names` order: what a result computed
/// against the world now depends on when a mover is near (a reach test, cached per base pose).
std::vector<Eigen::Vector3d> mover_positions(const world::Simulation& sim);

/// Whether every mover is within `kMoverStill` of where `before` saw it.
bool movers_still(const world::Simulation& sim, const std::vector<Eigen::Vector3d>& before);
inline constexpr double kMoverStill = 0.01;  ///< metres

}  // namespace pabt::planner::manipulation
