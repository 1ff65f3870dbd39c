#pragma once

// The geometry of putting a held object down upright: from how the gripper holds the object
// now, the direction the gripper must come in along so that the object ends standing on the
// face it stood on when it was taken. Pure geometry (world frame, metres), apart from the arm
// planning that solves IK for it (planner/manipulation/reach_planner.cpp), so that it is
// tested on its own.

#include <Eigen/Geometry>

namespace pabt::planner {

/// How a held object is put down: the approach and where the TCP is relative to the object.
struct ReleaseApproach {
  /// Unit, world frame: the direction the TCP moves in as it puts the object down (straight
  /// down for a top-down grasp, level from the robot for a side grasp).
  Eigen::Vector3d approach = Eigen::Vector3d(0, 0, -1);
  /// Metres from the TCP to the object's centre along the TCP's approach axis.
  double along = 0.0;
  /// The gripper's approach axis rises more steeply than `highest_approach` now (a motion
  /// stopped short left the arm raised): IK from where the arm is may then fold it into the
  /// robot, and a caller may solve once more from a travel pose.
  bool gripper_points_up = false;
};

/// What a release approach is computed from.
struct ReleaseGeometry {
  /// The TCP's pose now, world frame, with its z axis along the approach (the frame of
  /// planner/motion/callbacks.hpp).
  Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
  /// The held object's pose now, world frame.
  Eigen::Isometry3d object = Eigen::Isometry3d::Identity();
  /// The object rolls when it lies on its side (a cylinder): only its own axis may be put up.
  bool rolls_when_lying = false;
  /// The arm's first (yaw) joint, world x-y: the approach tilts in the vertical plane through
  /// it, the only plane a yaw-then-pitch arm can tilt its approach in.
  Eigen::Vector2d shoulder = Eigen::Vector2d::Zero();
  /// Where the object's centre is to be put down, world frame.
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  /// The base's heading (radians): the horizontal direction when `centre` is above the
  /// shoulder.
  double base_heading = 0.0;
  /// Cosine with the world's up above which an approach is not tried: an arm cannot put an
  /// object down from below.
  double highest_approach = 0.1;
};

/// The approach that puts the object down upright: it makes the same angle with the world's
/// up as the TCP's approach axis makes with the object's up now. The object's up is the body
/// axis that points most nearly up now (the arm carries an object as it took it); when the
/// gripper points up now, or that would need the gripper to come from below, it is the axis
/// a gripper pointing down holds up (the one most nearly along the approach; a rolling
/// object's own axis), and the approach is level or descending.
ReleaseApproach release_approach(const ReleaseGeometry& g);

}  // namespace pabt::planner
