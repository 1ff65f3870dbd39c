#include "planner/sampling/release_approach.hpp"

#include <algorithm>
#include <cmath>

namespace pabt::planner {

ReleaseApproach release_approach(const ReleaseGeometry& g) {
  ReleaseApproach out;
  const Eigen::Isometry3d& tcp = g.tcp;
  const Eigen::Isometry3d& object = g.object;
  const Eigen::Isometry3d tcp_T_object = tcp.inverse() * object;
  // The object's axis that points most nearly up now is the one to put up again: the arm
  // carries an object as it took it, with the gripper pointing down or level.
  int k = 0;
  for (int i = 1; i < 3; ++i) {
    if (std::abs(object.linear()(2, i)) > std::abs(object.linear()(2, k))) k = i;
  }
  double sign = object.linear()(2, k) >= 0.0 ? 1.0 : -1.0;
  double cos_up = std::clamp(sign * tcp_T_object.linear().col(k).z(), -1.0, 1.0);
  out.gripper_points_up = tcp.linear().col(2).z() > g.highest_approach;  // approach axis
  if (out.gripper_points_up || cos_up > g.highest_approach) {
    // The arm points the gripper up now (a motion stopped short left it so): "up now" says
    // nothing about how the object rests, and may even need the gripper to come from below.
    // Put up the axis that a gripper pointing down holds up: the one most nearly along the
    // approach (for a cylinder only its own axis: lying, it rolls).
    k = 2;
    for (int i = 0; i < 2 && !g.rolls_when_lying; ++i) {
      if (std::abs(tcp_T_object.linear()(2, i)) > std::abs(tcp_T_object.linear()(2, k))) k = i;
    }
    sign = tcp_T_object.linear()(2, k) > 0.0 ? -1.0 : 1.0;
    cos_up = std::clamp(sign * tcp_T_object.linear().col(k).z(), -1.0, 0.0);
  }
  // Level in the vertical plane through the arm's first (yaw) joint, the only plane a
  // yaw-then-pitch arm can tilt its approach in; the plane through the base's centre misses
  // it by the shoulder's offset, which IK's 0.05 rad approach tolerance does not forgive.
  Eigen::Vector2d toward = g.centre.head<2>() - g.shoulder;
  toward = toward.norm() > 1e-6
               ? toward.normalized()
               : Eigen::Vector2d(std::cos(g.base_heading), std::sin(g.base_heading));
  const double level = std::sqrt(1.0 - cos_up * cos_up);
  out.approach = Eigen::Vector3d(level * toward.x(), level * toward.y(), cos_up).normalized();
  out.along = tcp_T_object.translation().z();
  return out;
}

}  // namespace pabt::planner
