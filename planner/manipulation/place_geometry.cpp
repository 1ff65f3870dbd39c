#include "planner/manipulation/place_geometry.hpp"

namespace pabt::planner::manipulation {

std::optional<Eigen::Vector3d> place_point(const world::Simulation& sim,
                                           const PlaceRegistry& places, std::string_view place) {
  if (sim.object_exists(place)) return sim.object_pose(place).translation();
  for (const auto& r : sim.spec().regions) {
    if (r.name == place) {
      return Eigen::Vector3d(0.5 * (r.min.x() + r.max.x()), 0.5 * (r.min.y() + r.max.y()),
                             r.min.z());
    }
  }
  if (const auto& c = sim.spec().charger; c && c->name == place) {
    return Eigen::Vector3d(c->position.x(), c->position.y(), 0.0);
  }
  if (const Place* p = places.find(place)) {
    if (p->kind == PlaceKind::BasePose) return Eigen::Vector3d(p->base.x, p->base.y, 0.0);
    return p->pose.translation();
  }
  return std::nullopt;
}

world::IgnoreSet place_bodies(const world::Simulation& sim, const PlaceRegistry& places,
                              std::string_view place) {
  world::IgnoreSet bodies;
  if (sim.object_exists(place)) bodies.add(place);
  if (const Place* p = places.find(place); p != nullptr && !p->entity.empty())
    bodies.add(p->entity);
  return bodies;
}

}  // namespace pabt::planner::manipulation
