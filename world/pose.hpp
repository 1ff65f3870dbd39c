#pragma once

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace pabt::world {

/// A pose of the mobile base on the floor: SE(2), metres and radians (theta in (-π, π]).
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;

  Eigen::Vector2d position() const { return {x, y}; }
  /// The same pose as a 3D transform at floor height.
  Eigen::Isometry3d to_isometry(double z = 0.0) const {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = Eigen::Vector3d(x, y, z);
    t.linear() = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return t;
  }
  friend bool operator==(const Pose2&, const Pose2&) = default;
};

/// Wraps an angle to (-π, π].
inline double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * M_PI);
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

/// Planar distance between two base poses (heading ignored).
inline double planar_distance(const Pose2& a, const Pose2& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

/// Planar distance from `p` to the segment from `a` to `b` (headings ignored).
inline double distance_to_segment(const Pose2& p, const Pose2& a, const Pose2& b) {
  const Eigen::Vector2d ab = b.position() - a.position();
  const double len2 = ab.squaredNorm();
  const double f =
      len2 < 1e-12 ? 0.0 : std::clamp((p.position() - a.position()).dot(ab) / len2, 0.0, 1.0);
  return (p.position() - (a.position() + f * ab)).norm();
}

}  // namespace pabt::world
