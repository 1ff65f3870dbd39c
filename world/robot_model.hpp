#pragma once

// The robot as the world and the planner see it: a kinematic tree read from a URDF file, with
// the arms found by a naming convention, and forward kinematics over it.
//
// ## Conventions (docs/world.md has the full text)
// * The URDF's root link is the mobile base. Its frame lies on the floor (z = 0) at the centre
//   of the base, x forward, z up; the base pose (`Pose2`) places this frame in the world.
// * An arm is the chain of joints from the root to a link named `<arm>_gripper`; the prefix is
//   the arm's name ("arm", "left", "right"). The chain's revolute joints (at least 3) are the
//   arm's joints, base to gripper; fixed joints may sit anywhere in it. Arms branch from the
//   base: no joint is shared by two arms.
// * Each gripper has a TCP (grasp point) frame: a link `<arm>_tcp` attached to `<arm>_gripper`
//   by a fixed joint. Its x axis is the approach direction (out of the palm).
// * Collision geometry is boxes, cylinders (along their z axis), spheres and meshes (STL,
//   COLLADA, OBJ; collided as their convex hulls, world/mesh_loader.hpp). Visual geometry is
//   ignored. Joints are revolute or fixed, and every revolute joint belongs
//   to an arm.

#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "world/pose.hpp"
#include "world/scene_spec.hpp"

namespace pabt::world {

struct CollisionMesh;

/// One collision element of a link, placed in the link frame.
struct LinkCollision {
  /// For a mesh: a box the size of the mesh's bounding box (not necessarily centred on the
  /// link frame); `mesh` is then the geometry.
  Shape shape;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  std::shared_ptr<const CollisionMesh> mesh;  ///< null for a primitive
};

enum class JointType { Fixed, Revolute };

/// A link and the joint that connects it to its parent. Every link but the root has one.
struct LinkModel {
  std::string name;
  int parent = -1;    ///< index in `RobotModel::links()`; -1 for the root
  std::string joint;  ///< the joint from the parent (empty for the root)
  JointType joint_type = JointType::Fixed;
  /// Parent link frame → joint frame (URDF `<origin>`); the link frame is the joint frame
  /// rotated by the joint position about `axis`.
  Eigen::Isometry3d joint_origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit vector in the joint frame
  int arm = -1;          ///< the arm whose joints move this link; -1: rigid on the base
  int joint_index = -1;  ///< for a revolute joint: its index in that arm's joints
  std::vector<LinkCollision> collisions;
};

/// A revolute joint of an arm.
struct JointModel {
  std::string name;
  int link = -1;  ///< the child link it moves (index in `RobotModel::links()`)
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double lower = 0.0;         ///< rad
  double upper = 0.0;         ///< rad
  double max_velocity = 1.0;  ///< rad/s (URDF `velocity`; 1 rad/s when the file gives 0)
};

/// An arm: revolute joints from the base to a gripper, and the gripper's TCP frame.
struct ArmModel {
  std::string name;
  std::vector<JointModel> joints;  ///< base to gripper
  int gripper_link = -1;
  int tcp_link = -1;
  /// Every link this arm moves, parents before children (index in `RobotModel::links()`).
  std::vector<int> links;
  /// For `links[i]`: the position of its parent in `links`, or -1 when the parent is rigid on
  /// the base. Lets forward kinematics fill a flat array without searching.
  std::vector<int> parent_slot;
  int tcp_slot = -1;  ///< position of the TCP link in `links`
  /// An upper bound on the distance from the first joint to the TCP (metres): the sum of the
  /// link offsets along the chain. For sampling base poses near a target.
  double reach = 0.0;
  /// A ball, in the root frame, that holds every TCP position the arm can take whatever its
  /// joints: around the first joint, or around the second when the first turns about an axis
  /// through it (a yaw joint under a shoulder pitch); the radius sums the link offsets beyond
  /// the centre. Tighter than `reach`: for refusing IK queries that cannot succeed.
  Eigen::Vector3d workspace_centre = Eigen::Vector3d::Zero();
  double workspace_radius = 0.0;

  std::size_t dof() const { return joints.size(); }
};

/// Link and TCP poses of one arm, in the world frame. Reuse one object across calls to
/// `RobotModel::fk`: after the first call it does not allocate.
struct ArmFk {
  std::vector<Eigen::Isometry3d> link_poses;  ///< parallel to `ArmModel::links`
  Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
};

/// Joint positions of every arm, indexed like `RobotModel::arms()`.
using ArmJoints = std::vector<std::vector<double>>;

/// More links than this are refused: a mobile manipulator has tens; the bound keeps a
/// generated or corrupt file from costing minutes of collision setup.
inline constexpr std::size_t kMaxRobotLinks = 1000;

/// The kinematic model of a mobile manipulator, read from URDF by `load`.
class RobotModel {
 public:
  /// Reads and checks a URDF file. Throws `WorldError` naming the file and the part at fault
  /// when the file does not parse, a link or joint it names is missing, a mesh cannot be
  /// loaded (then also its line), a joint type is not supported, or an arm has fewer than 3
  /// revolute joints; and, with the line of the element (`FILE:LINE: ...`), when the elements
  /// nest deeper than `kMaxUrdfDepth`, the robot has more than `kMaxRobotLinks` links, a
  /// joint's child is its parent or the joints form a loop, or a size, mass, inertia, origin,
  /// axis or limit is not a finite number in its range. `package://` mesh URIs are looked up
  /// in `packages`, then in `PABT_PACKAGE_PATH` (world/package_resolver.hpp).
  static RobotModel load(const std::filesystem::path& urdf, const PackageMap& packages = {});

  const std::string& name() const { return name_; }
  const std::filesystem::path& source() const { return source_; }

  std::span<const LinkModel> links() const { return links_; }
  const LinkModel& link(std::size_t i) const { return links_.at(i); }
  std::optional<std::size_t> find_link(std::string_view name) const;
  /// Throws `WorldError` for an unknown link.
  std::size_t link_index(std::string_view name) const;

  std::span<const ArmModel> arms() const { return arms_; }
  const ArmModel& arm(std::size_t i) const { return arms_.at(i); }
  std::optional<std::size_t> find_arm(std::string_view name) const;
  /// Throws `WorldError` for an unknown arm.
  std::size_t arm_index(std::string_view name) const;

  /// The pose of link `i` relative to the root frame when it is rigid on the base (identity
  /// for the root); undefined for arm links.
  const Eigen::Isometry3d& base_offset(std::size_t i) const { return base_offsets_[i]; }

  /// Joint positions clamped to the arm's limits.
  std::vector<double> clamp(std::size_t arm, std::span<const double> q) const;
  /// True when `q` has the arm's dof and every value is within its limits.
  bool within_limits(std::size_t arm, std::span<const double> q) const;
  /// All arms at zero, clamped to their limits.
  ArmJoints zero_joints() const;

  // ---- forward kinematics (kinematics.cpp) ------------------------------------------------

  /// Poses of the links that arm `arm` moves and of its TCP, for joint positions `q` (size
  /// dof) and base pose `base`. Does not allocate once `out` has been used for this arm.
  void fk(std::size_t arm, std::span<const double> q, const Pose2& base, ArmFk& out) const;
  ArmFk fk(std::string_view arm, std::span<const double> q, const Pose2& base) const;
  /// Only the TCP pose (the cheapest query; for numerical IK). Does not allocate.
  Eigen::Isometry3d tcp_pose(std::size_t arm, std::span<const double> q, const Pose2& base) const;
  /// `ArmModel::workspace_centre` in the world for base pose `base`: every TCP position the
  /// arm can take there lies within `ArmModel::workspace_radius` of it.
  Eigen::Vector3d workspace_centre(std::size_t arm, const Pose2& base) const {
    return base.to_isometry() * arms_.at(arm).workspace_centre;
  }
  /// The geometric Jacobian of the TCP (rows: linear velocity, then angular velocity, both in
  /// the world frame; columns: the arm's joints) at `q`.
  Eigen::Matrix<double, 6, Eigen::Dynamic> tcp_jacobian(std::size_t arm, std::span<const double> q,
                                                        const Pose2& base) const;
  /// Every link's pose: `out[i]` is link i in the world. `q[a]` are arm a's joints. Does not
  /// allocate once `out` has the size of `links()`.
  void fk_all(const Pose2& base, const ArmJoints& q, std::vector<Eigen::Isometry3d>& out) const;

 private:
  friend class RobotModelBuilder;
  std::string name_;
  std::filesystem::path source_;
  std::vector<LinkModel> links_;  // parents before children; [0] is the root
  std::vector<ArmModel> arms_;    // sorted by name
  std::vector<Eigen::Isometry3d> base_offsets_;
};

/// The prefix convention, spelt out once: the link names that make an arm.
std::string gripper_link_name(std::string_view arm);
std::string tcp_link_name(std::string_view arm);

}  // namespace pabt::world
