#include "planner/manipulation/mover_checks.hpp"

namespace pabt::planner::manipulation {

std::optional<std::string> mover_over(world::Simulation& sim, const Eigen::Vector3d& point) {
  const std::vector<std::string> movers = sim.mover_names();
  if (movers.empty()) return std::nullopt;
  const double height = kPlaceColumnBelow + kPlaceColumnAbove;
  const world::Shape column = world::Shape::cylinder(kPlaceColumnRadius, height);
  const Eigen::Isometry3d at = world::make_pose(
      point + Eigen::Vector3d(0, 0, 0.5 * (kPlaceColumnAbove - kPlaceColumnBelow)));
  // Tested against one mover at a time, to name it: everything else is ignored.
  for (const std::string& mover : movers) {
    world::IgnoreSet others;
    others.add(world::BodyCategory::Furniture)
        .add(world::BodyCategory::Object)
        .add(world::BodyCategory::Robot);
    for (const std::string& m : movers) {
      if (m != mover) others.add(m);
    }
    if (!sim.collision_scene().shape_free(column, at, others)) return mover;
  }
  return std::nullopt;
}

std::vector<Eigen::Vector3d> mover_positions(const world::Simulation& sim) {
  std::vector<Eigen::Vector3d> out;
  for (const std::string& m : sim.mover_names())
    out.push_back(sim.mover_position(m));
  return out;
}

bool movers_still(const world::Simulation& sim, const std::vector<Eigen::Vector3d>& before) {
  const std::vector<std::string> movers = sim.mover_names();
  if (movers.size() != before.size()) return false;
  for (std::size_t i = 0; i < movers.size(); ++i) {
    if ((sim.mover_position(movers[i]) - before[i]).norm() > kMoverStill) return false;
  }
  return true;
}

}  // namespace pabt::planner::manipulation
