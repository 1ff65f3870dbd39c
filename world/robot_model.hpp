#pragma once

// The robot as the world and the planner see it: a kinematic tree read from a URDF file, its
// arms declared by the scenario (`RobotOptions::arm_groups`) or found by a naming convention,
// the other joints held where the scenario puts them, and forward kinematics over it.
//
// ## Conventions (docs/world.md has the full text)
// * The URDF's root link is the mobile base. Its frame lies on the floor (z = 0) at the centre
//   of the base, x forward, z up; the base pose (`Pose2`) places this frame in the world.
// * Joints are fixed, revolute, continuous (unbounded: positions kept in (-π, π], paths take
//   the shorter way round) or prismatic (metres), anywhere in the tree; a `<mimic>` joint
//   follows its leader (multiplier · leader + offset) wherever that is. Floating and planar
//   joints are refused.
// * An arm is a chain of moving joints ending in a gripper link, with a TCP (grasp point)
//   frame whose x axis is the approach direction (out of the palm). Either declared, like a
//   MoveIt SRDF group (`ArmGroupSpec`: the revolute, continuous and prismatic joints from
//   `base_link` to `tip_link`, so a torso lift may be one of them; the TCP a frame fixed in a
//   link; finger joints opened and closed with the hand), or, when none is declared, found by
//   name: the revolute and continuous joints from the root to a link `<arm>_gripper` (the
//   prefix is the arm's name), whose TCP is a link `<arm>_tcp` fixed to it. An arm has at
//   least 3 joints; no joint belongs to two arms.
// * Every other joint (wheels, head pan/tilt, a torso outside the groups) is held: at
//   `RobotOptions::held_joints`, else at zero clamped to its limits. Links that only held and
//   fixed joints separate from the root move rigidly with the base (`base_offset`).
// * Collision geometry is boxes, cylinders (along their z axis), spheres and meshes (STL,
//   COLLADA, OBJ; collided as their convex hulls, world/mesh_loader.hpp). Visual geometry is
//   not read here: the replay page reads it with world/link_visuals.hpp.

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
#include "world/robot_options.hpp"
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

  /// Where `shape` stands in the link frame: `origin`, and for a mesh moved on to the centre
  /// of its bounding box (a published mesh is rarely centred on its own frame).
  Eigen::Isometry3d shape_pose() const;
};

/// URDF joint types pabt moves (floating and planar joints are refused at load).
enum class JointType { Fixed, Revolute, Continuous, Prismatic };

/// True for the joints whose position is an angle.
inline bool rotates(JointType t) {
  return t == JointType::Revolute || t == JointType::Continuous;
}

/// A link and the joint that connects it to its parent. Every link but the root has one.
struct LinkModel {
  std::string name;
  int parent = -1;    ///< index in `RobotModel::links()`; -1 for the root
  std::string joint;  ///< the joint from the parent (empty for the root)
  JointType joint_type = JointType::Fixed;
  /// Parent link frame → joint frame (URDF `<origin>`); the link frame is the joint frame
  /// rotated about (revolute, continuous) or moved along (prismatic) `axis` by the position.
  Eigen::Isometry3d joint_origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit vector in the joint frame
  /// The joint's limits (rad or m); [-π, π] for a continuous joint, 0 for a fixed one.
  double lower = 0.0;
  double upper = 0.0;
  double max_velocity = 1.0;  ///< rad/s or m/s (URDF `velocity`; 1 when the file gives 0)
  int arm = -1;               ///< the arm whose joints move this link; -1: rigid on the base
  int joint_index = -1;       ///< for an arm joint: its index in that arm's joints
  int finger_index = -1;      ///< for a gripper joint: its index in that arm's `ArmModel::fingers`
  /// A mimic joint: the link whose joint it follows (never itself a mimic: chains of mimics
  /// are composed at load), and how: position = multiplier · leader position + offset.
  int mimic_of = -1;
  double mimic_multiplier = 1.0;
  double mimic_offset = 0.0;
  /// A held joint (no arm's, no finger, no mimic): the position it is held at.
  double held_position = 0.0;
  /// Whether the joint's position changes while the robot acts (an arm or gripper joint, or a
  /// mimic of one). Links separated only by joints that do not move are one rigid body.
  bool moves = false;
  std::vector<LinkCollision> collisions;
};

/// A moving joint of an arm: revolute, continuous or prismatic.
struct JointModel {
  std::string name;
  int link = -1;  ///< the child link it moves (index in `RobotModel::links()`)
  JointType type = JointType::Revolute;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double lower = 0.0;         ///< rad (m for a prismatic joint); -π for a continuous joint
  double upper = 0.0;         ///< rad (m); π for a continuous joint
  double max_velocity = 1.0;  ///< rad/s or m/s (URDF `velocity`; 1 when the file gives 0)

  /// An unbounded joint: its positions are angles in [-π, π] that wrap, and a path between two
  /// of them takes the shorter way round (`shortest_joint_step`).
  bool wraps() const { return type == JointType::Continuous; }
};

/// A finger joint of an arm's gripper: where it stands with the hand open and closed.
struct FingerJoint {
  std::string name;
  int link = -1;  ///< the child link it moves
  double open = 0.0;
  double closed = 0.0;
};

/// An arm: moving joints from the base to a gripper, and the gripper's TCP frame.
struct ArmModel {
  std::string name;
  std::vector<JointModel> joints;  ///< base to gripper
  /// Finger joints (declared arm groups only): at `open` while the hand is empty, at `closed`
  /// while it holds (`RobotModel::fk_all`'s `opening`).
  std::vector<FingerJoint> fingers;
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

/// Parent link frame → link frame of link `l` with its joint at `position` (rad or m).
Eigen::Isometry3d joint_transform(const LinkModel& l, double position);

/// The shortest signed step from `from` to `to` of a joint: `to - from`, or for a joint that
/// wraps the angle in [-π, π] that turns `from` onto `to` the shorter way.
double shortest_joint_step(const JointModel& joint, double from, double to);

/// The kinematic model of a mobile manipulator, read from URDF by `load`.
class RobotModel {
 public:
  /// Reads and checks a URDF file. Throws `WorldError` naming the file and the part at fault
  /// when the file does not parse, a link or joint it names is missing, a mesh cannot be
  /// loaded (then also its line), or an arm has fewer than 3 joints; and, with the line of the
  /// element (`FILE:LINE: ...`), when the elements nest deeper than `kMaxUrdfDepth`, the robot
  /// has more than `kMaxRobotLinks` links, a joint's child is its parent or the joints form a
  /// loop, a joint is floating or planar, a mimic joint's leader is missing (or a mimic loop),
  /// or a size, mass, inertia, origin, axis or limit is not a finite number in its range.
  /// Throws `RobotOptionError` (its `subject` the option's scenario key) for a held joint that
  /// is unknown, not held or outside its limits, and an arm group that names a missing link or
  /// joint, whose tip is not below its base, that shares a joint with another group, or whose
  /// gripper joints are not its own. `package://` mesh URIs are looked up in
  /// `options.packages`, then in `PABT_PACKAGE_PATH` (world/package_resolver.hpp).
  static RobotModel load(const std::filesystem::path& urdf, const RobotOptions& options = {});
  static RobotModel load(const std::filesystem::path& urdf, const PackageMap& packages) {
    return load(urdf, RobotOptions{packages, {}, {}});
  }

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

  /// The link whose parent joint is named `joint`, if any.
  std::optional<std::size_t> find_joint(std::string_view joint) const;

  /// The pose of link `i` relative to the root frame when it is rigid on the base (identity
  /// for the root), held joints at their positions; undefined for arm links.
  const Eigen::Isometry3d& base_offset(std::size_t i) const { return base_offsets_[i]; }

  /// Joint positions clamped to the arm's limits (a continuous joint's wrapped to (-π, π]).
  std::vector<double> clamp(std::size_t arm, std::span<const double> q) const;
  /// True when `q` has the arm's dof and every value is within its limits.
  bool within_limits(std::size_t arm, std::span<const double> q) const;
  /// All arms at zero, clamped to their limits.
  ArmJoints zero_joints() const;

  // ---- forward kinematics (kinematics.cpp) ------------------------------------------------

  /// Poses of the links that arm `arm` moves and of its TCP, for joint positions `q` (size
  /// dof) and base pose `base`, its fingers at `opening` as in `fk_all` (1 open, 0 closed;
  /// `Simulation::gripper_opening` is the hand's actual one). Does not allocate once `out` has
  /// been used for this arm.
  void fk(std::size_t arm, std::span<const double> q, const Pose2& base, ArmFk& out,
          double opening = 1.0) const;
  ArmFk fk(std::string_view arm, std::span<const double> q, const Pose2& base,
           double opening = 1.0) const;
  /// Only the TCP pose (the cheapest query; for numerical IK). Does not allocate. `opening`
  /// matters only for a TCP on a finger link (a TCP on the hand, as usual, is where it is
  /// whatever the fingers do).
  Eigen::Isometry3d tcp_pose(std::size_t arm, std::span<const double> q, const Pose2& base,
                             double opening = 1.0) const;
  /// `ArmModel::workspace_centre` in the world for base pose `base`: every TCP position the
  /// arm can take there lies within `ArmModel::workspace_radius` of it.
  Eigen::Vector3d workspace_centre(std::size_t arm, const Pose2& base) const {
    return base.to_isometry() * arms_.at(arm).workspace_centre;
  }
  /// The geometric Jacobian of the TCP (rows: linear velocity, then angular velocity, both in
  /// the world frame; columns: the arm's joints) at `q`.
  Eigen::Matrix<double, 6, Eigen::Dynamic> tcp_jacobian(std::size_t arm, std::span<const double> q,
                                                        const Pose2& base) const;
  /// Every link's pose: `out[i]` is link i in the world. `q[a]` are arm a's joints;
  /// `opening[a]` places arm a's fingers, 1 open, 0 closed, in between linearly (empty: all
  /// open). Does not allocate once `out` has the size of `links()`.
  void fk_all(const Pose2& base, const ArmJoints& q, std::vector<Eigen::Isometry3d>& out,
              std::span<const double> opening = {}) const;

 private:
  friend class RobotModelBuilder;
  /// The position of link `l`'s joint when its arm's joints are `q` and its fingers at
  /// `opening` (a held joint's is constant; a fixed joint's is 0).
  double joint_position(const LinkModel& l, std::span<const double> q, double opening) const;
  double own_position(const LinkModel& l, std::span<const double> q, double opening) const;
  std::string name_;
  std::filesystem::path source_;
  std::vector<LinkModel> links_;  // parents before children; [0] is the root
  std::vector<ArmModel> arms_;    // sorted by name
  std::vector<Eigen::Isometry3d> base_offsets_;
};

/// The prefix convention, spelt out once: the link names that make an arm (when the scenario
/// declares none).
std::string gripper_link_name(std::string_view arm);
std::string tcp_link_name(std::string_view arm);

}  // namespace pabt::world
