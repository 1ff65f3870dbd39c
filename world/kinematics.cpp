// Forward kinematics of `RobotModel`: products of fixed joint origins and joint motions
// (rotations about, or translations along, the joint axes), in link order (parents before
// children), so one pass fills every pose. Nothing here allocates once the output has its
// size: the planner's numerical IK calls this in its inner loop.

#include <numbers>
#include <string>

#include "world/pose.hpp"
#include "world/robot_model.hpp"
#include "world/world_error.hpp"

namespace pabt::world {
Eigen::Isometry3d joint_transform(const LinkModel& l, double q) {
  Eigen::Isometry3d t = l.joint_origin;
  switch (l.joint_type) {
    case JointType::Fixed:
      break;
    case JointType::Revolute:
    case JointType::Continuous:
      t.linear() = t.linear() * Eigen::AngleAxisd(q, l.axis).toRotationMatrix();
      break;
    case JointType::Prismatic:
      t.translation() += t.linear() * (q * l.axis);
      break;
  }
  return t;
}

namespace {

void check_dof(const ArmModel& arm, std::span<const double> q) {
  if (q.size() != arm.dof())
    throw WorldError("arm '" + arm.name + "': " + std::to_string(q.size()) +
                     " joint values given, the arm has " + std::to_string(arm.dof()));
}

}  // namespace

double shortest_joint_step(const JointModel& joint, double from, double to) {
  return joint.wraps() ? wrap_angle(to - from) : to - from;
}

double RobotModel::own_position(const LinkModel& l, std::span<const double> q,
                                double opening) const {
  if (l.joint_index >= 0) return q[l.joint_index];
  if (l.finger_index >= 0) {
    const FingerJoint& f = arms_[l.arm].fingers[l.finger_index];
    return f.closed + opening * (f.open - f.closed);
  }
  return l.held_position;
}

double RobotModel::joint_position(const LinkModel& l, std::span<const double> q,
                                  double opening) const {
  if (l.mimic_of < 0) return own_position(l, q, opening);
  return l.mimic_multiplier * own_position(links_[l.mimic_of], q, opening) + l.mimic_offset;
}

void RobotModel::fk(std::size_t arm_index, std::span<const double> q, const Pose2& base, ArmFk& out,
                    double opening) const {
  const ArmModel& arm = arms_.at(arm_index);
  check_dof(arm, q);
  out.link_poses.resize(arm.links.size());
  const Eigen::Isometry3d base_pose = base.to_isometry();
  for (std::size_t s = 0; s < arm.links.size(); ++s) {
    const LinkModel& l = links_[arm.links[s]];
    const Eigen::Isometry3d& parent = arm.parent_slot[s] >= 0 ? out.link_poses[arm.parent_slot[s]]
                                                              : base_pose * base_offsets_[l.parent];
    out.link_poses[s] = parent * joint_transform(l, joint_position(l, q, opening));
  }
  out.tcp = out.link_poses[arm.tcp_slot];
}

ArmFk RobotModel::fk(std::string_view arm, std::span<const double> q, const Pose2& base,
                     double opening) const {
  ArmFk out;
  fk(arm_index(arm), q, base, out, opening);
  return out;
}

Eigen::Isometry3d RobotModel::tcp_pose(std::size_t arm_index, std::span<const double> q,
                                       const Pose2& base, double opening) const {
  const ArmModel& arm = arms_.at(arm_index);
  check_dof(arm, q);
  // Walk the chain from the TCP up to the first arm link, then multiply top-down.
  Eigen::Isometry3d below = Eigen::Isometry3d::Identity();
  int slot = arm.tcp_slot;
  int l = arm.tcp_link;
  for (; slot >= 0; slot = arm.parent_slot[slot]) {
    l = arm.links[slot];
    const LinkModel& link = links_[l];
    below = joint_transform(link, joint_position(link, q, opening)) * below;
  }
  return base.to_isometry() * base_offsets_[links_[l].parent] * below;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> RobotModel::tcp_jacobian(std::size_t arm_index,
                                                                  std::span<const double> q,
                                                                  const Pose2& base) const {
  const ArmModel& arm = arms_.at(arm_index);
  ArmFk f;
  fk(arm_index, q, base, f);
  Eigen::Matrix<double, 6, Eigen::Dynamic> j =
      Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, static_cast<Eigen::Index>(arm.dof()));
  const Eigen::Vector3d tcp = f.tcp.translation();
  // The joints between the TCP and the base: an arm joint's column, and a mimic of one adds
  // its own motion, scaled by its multiplier, to its leader's column.
  for (int s = arm.tcp_slot; s >= 0; s = arm.parent_slot[s]) {
    const LinkModel& l = links_[arm.links[s]];
    const LinkModel& driver = l.mimic_of >= 0 ? links_[l.mimic_of] : l;
    if (driver.joint_index < 0 || l.joint_type == JointType::Fixed) continue;
    const double scale = l.mimic_of >= 0 ? l.mimic_multiplier : 1.0;
    // The link frame is the joint frame moved along or about the axis, so the axis is the same
    // in both.
    const Eigen::Vector3d axis = f.link_poses[s].linear() * l.axis;
    Eigen::Matrix<double, 6, 1> column;
    if (l.joint_type == JointType::Prismatic)
      column << axis, Eigen::Vector3d::Zero();
    else
      column << axis.cross(tcp - f.link_poses[s].translation()), axis;
    j.col(driver.joint_index) += scale * column;
  }
  return j;
}

void RobotModel::fk_all(const Pose2& base, const ArmJoints& q, std::vector<Eigen::Isometry3d>& out,
                        std::span<const double> opening) const {
  if (q.size() != arms_.size())
    throw WorldError("robot '" + name_ + "': joint values for " + std::to_string(q.size()) +
                     " arms given, the robot has " + std::to_string(arms_.size()));
  for (std::size_t a = 0; a < arms_.size(); ++a)
    check_dof(arms_[a], q[a]);
  out.resize(links_.size());
  const Eigen::Isometry3d base_pose = base.to_isometry();
  out[0] = base_pose;
  for (std::size_t i = 1; i < links_.size(); ++i) {
    const LinkModel& l = links_[i];
    if (l.arm < 0) {
      out[i] = base_pose * base_offsets_[i];
      continue;
    }
    const double open = opening.empty() ? 1.0 : opening[l.arm];
    out[i] = out[l.parent] * joint_transform(l, joint_position(l, q[l.arm], open));
  }
}

}  // namespace pabt::world
