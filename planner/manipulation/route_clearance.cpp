#include "planner/manipulation/route_clearance.hpp"

#include <algorithm>
#include <vector>

#include "world/mesh_loader.hpp"

namespace pabt::planner::manipulation {

double footprint_radius(const world::RobotModel& robot, const world::ArmJoints& q) {
  std::vector<Eigen::Isometry3d> links;
  robot.fk_all(world::Pose2{0.0, 0.0, 0.0}, q, links);
  double radius = 0.0;
  const auto reach = [&radius](const Eigen::Vector3d& p) {
    radius = std::max(radius, p.head<2>().norm());
  };
  for (std::size_t i = 0; i < robot.links().size() && i < links.size(); ++i) {
    for (const world::LinkCollision& c : robot.links()[i].collisions) {
      const Eigen::Isometry3d frame = links[i] * c.origin;
      if (c.mesh != nullptr) {
        for (const Eigen::Vector3d& v : c.mesh->vertices)
          reach(frame * v);
        continue;
      }
      const Eigen::Vector3d half = 0.5 * c.shape.size;
      for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d s{corner & 1 ? 1.0 : -1.0, corner & 2 ? 1.0 : -1.0,
                                corner & 4 ? 1.0 : -1.0};
        reach(frame * half.cwiseProduct(s));
      }
    }
  }
  return radius;
}

double object_reach(const world::Shape& shape) {
  return 0.5 * shape.size.norm();
}

double route_clearance(double footprint, const world::Shape& shape, double resume_distance) {
  return footprint + object_reach(shape) + resume_distance;
}

}  // namespace pabt::planner::manipulation
