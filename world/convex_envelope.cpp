#include "world/convex_envelope.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "world/world_error.hpp"

namespace pabt::world {

std::shared_ptr<const CollisionMesh> convex_envelope(std::span<const Eigen::Vector3d> points,
                                                     double margin) {
  if (points.size() < 4) return nullptr;
  auto hull = std::make_shared<CollisionMesh>();
  hull->vertices.assign(points.begin(), points.end());
  try {
    compute_convex_hull(*hull);
  } catch (const WorldError&) {
    return nullptr;  // flat
  }
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& v : hull->hull_vertices)
    centre += v;
  centre /= static_cast<double>(hull->hull_vertices.size());
  // Bullet's hull is computed on an integer grid in single precision: its corners can stand
  // ~1e-4 of the extent away from the points, some of which then stick out of it. So each
  // face must move out by the margin plus the farthest any point sticks out of it, and the
  // scale is the largest such move over the face's distance from the centroid.
  double scale = 1.0;
  for (std::size_t at = 0; at < hull->hull_faces.size();
       at += 1 + static_cast<std::size_t>(hull->hull_faces[at])) {
    const auto corner = [&](std::size_t k) -> const Eigen::Vector3d& {
      return hull->hull_vertices[static_cast<std::size_t>(hull->hull_faces[at + 1 + k])];
    };
    // Newell's normal: robust for a polygon with nearly collinear corners.
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    const auto n = static_cast<std::size_t>(hull->hull_faces[at]);
    for (std::size_t k = 0; k < n; ++k)
      normal += corner(k).cross(corner((k + 1) % n));
    if (!(normal.norm() > 0.0)) continue;  // a degenerate face bounds nothing
    normal.normalize();
    const double distance = normal.dot(corner(0) - centre);  // > 0: the normal points out
    if (!(std::abs(distance) > 1e-6)) return nullptr;
    if (distance < 0.0) normal = -normal;
    double out = 0.0;  // how far the points stick out of this face
    for (const Eigen::Vector3d& p : points)
      out = std::max(out, normal.dot(p - corner(0)));
    scale = std::max(scale, 1.0 + (margin + out) / std::abs(distance));
  }
  hull->vertices.clear();  // the hull is what collides; the points are not needed again
  for (Eigen::Vector3d& v : hull->hull_vertices)
    v = centre + scale * (v - centre);
  const double s3 = scale * scale * scale;
  hull->hull_volume *= s3;
  hull->min = hull->max = hull->hull_vertices.front();
  for (const Eigen::Vector3d& v : hull->hull_vertices) {
    hull->min = hull->min.cwiseMin(v);
    hull->max = hull->max.cwiseMax(v);
  }
  hull->collides_as_hull = true;
  return hull;
}

}  // namespace pabt::world
