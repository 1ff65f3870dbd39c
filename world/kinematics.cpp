// Forward kinematics of `RobotModel`: products of fixed joint origins and rotations about the
// joint axes, in link order (parents before children), so one pass fills every pose. Nothing
// here allocates once the output has its size: the planner's numerical IK calls this in its
// inner loop.

#include <string>

#include "world/robot_model.hpp"
#include "world/world_error.hpp"

namespace pabt::world {
namespace {

Eigen::Isometry3d joint_transform(const LinkModel& l, double q) {
  if (l.joint_type == JointType::Fixed) return l.joint_origin;
  Eigen::Isometry3d t = l.joint_origin;
  t.linear() = t.linear() * Eigen::AngleAxisd(q, l.axis).toRotationMatrix();
  return t;
}

void check_dof(const ArmModel& arm, std::span<const double> q) {
  if (q.size() != arm.dof())
    throw WorldError("arm '" + arm.name + "': " + std::to_string(q.size()) +
                     " joint values given, the arm has " + std::to_string(arm.dof()));
}

}  // namespace

void RobotModel::fk(std::size_t arm_index, std::span<const double> q, const Pose2& base,
                    ArmFk& out) const {
  const ArmModel& arm = arms_.at(arm_index);
  check_dof(arm, q);
  out.link_poses.resize(arm.links.size());
  const Eigen::Isometry3d base_pose = base.to_isometry();
  for (std::size_t s = 0; s < arm.links.size(); ++s) {
    const LinkModel& l = links_[arm.links[s]];
    const Eigen::Isometry3d& parent = arm.parent_slot[s] >= 0 ? out.link_poses[arm.parent_slot[s]]
                                                              : base_pose * base_offsets_[l.parent];
    out.link_poses[s] = parent * joint_transform(l, l.joint_index >= 0 ? q[l.joint_index] : 0.0);
  }
  out.tcp = out.link_poses[arm.tcp_slot];
}

ArmFk RobotModel::fk(std::string_view arm, std::span<const double> q, const Pose2& base) const {
  ArmFk out;
  fk(arm_index(arm), q, base, out);
  return out;
}

Eigen::Isometry3d RobotModel::tcp_pose(std::size_t arm_index, std::span<const double> q,
                                       const Pose2& base) const {
  const ArmModel& arm = arms_.at(arm_index);
  check_dof(arm, q);
  // Walk the chain from the TCP up to the first arm link, then multiply top-down.
  Eigen::Isometry3d below = Eigen::Isometry3d::Identity();
  int slot = arm.tcp_slot;
  int l = arm.tcp_link;
  for (; slot >= 0; slot = arm.parent_slot[slot]) {
    l = arm.links[slot];
    const LinkModel& link = links_[l];
    below = joint_transform(link, link.joint_index >= 0 ? q[link.joint_index] : 0.0) * below;
  }
  return base.to_isometry() * base_offsets_[links_[l].parent] * below;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> RobotModel::tcp_jacobian(std::size_t arm_index,
                                                                  std::span<const double> q,
                                                                  const Pose2& base) const {
  const ArmModel& arm = arms_.at(arm_index);
  ArmFk f;
  fk(arm_index, q, base, f);
  Eigen::Matrix<double, 6, Eigen::Dynamic> j(6, arm.dof());
  const Eigen::Vector3d tcp = f.tcp.translation();
  for (std::size_t s = 0; s < arm.links.size(); ++s) {
    const LinkModel& l = links_[arm.links[s]];
    if (l.joint_index < 0) continue;
    // The link frame is the joint frame rotated about the axis, so the axis is the same in both.
    const Eigen::Vector3d axis = f.link_poses[s].linear() * l.axis;
    const Eigen::Vector3d origin = f.link_poses[s].translation();
    j.col(l.joint_index) << axis.cross(tcp - origin), axis;
  }
  return j;
}

void RobotModel::fk_all(const Pose2& base, const ArmJoints& q,
                        std::vector<Eigen::Isometry3d>& out) const {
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
    out[i] = l.arm < 0 ? base_pose * base_offsets_[i]
                       : out[l.parent] *
                             joint_transform(l, l.joint_index >= 0 ? q[l.arm][l.joint_index] : 0.0);
  }
}

}  // namespace pabt::world
