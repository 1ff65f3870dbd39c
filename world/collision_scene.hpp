#pragma once

// An FCL mirror of the simulation for the planner's validity checks: furniture, objects,
// movers and the robot's links (from the URDF geometry), refreshed on demand from the Bullet
// world. FCL's headers stay in collision_scene.cpp.

#include <cstddef>
#include <initializer_list>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "world/geometry.hpp"
#include "world/names.hpp"
#include "world/pose.hpp"
#include "world/robot_model.hpp"
#include "world/scene_spec.hpp"
#include "world/self_collision_matrix.hpp"

namespace pabt::world {

/// What a body in the scene is. Robot links are named `robot/<link>`.
enum class BodyCategory { Furniture, Object, Mover, Robot };

std::string_view to_string(BodyCategory c);

/// Bodies a query leaves out, by name and by category. `{"cube"}` ignores the object about to
/// be picked (or, when it is held, takes it out of the hand for the query);
/// `IgnoreSet().add(BodyCategory::Object)` tests against furniture and movers only; adding
/// `BodyCategory::Robot` turns self-collision checks off. Robot links can be named too
/// (`"robot/arm_gripper"`).
class IgnoreSet {
 public:
  IgnoreSet() = default;
  IgnoreSet(std::initializer_list<std::string_view> names) {
    for (std::string_view n : names)
      add(n);
  }
  IgnoreSet& add(std::string_view name) {
    names_.emplace_back(name);
    return *this;
  }
  IgnoreSet& add(BodyCategory c) {
    categories_ |= 1u << static_cast<unsigned>(c);
    return *this;
  }
  bool ignores(BodyCategory c) const { return (categories_ >> static_cast<unsigned>(c)) & 1u; }
  bool ignores_name(std::string_view name) const {
    for (const std::string& n : names_)
      if (n == name) return true;
    return false;
  }
  bool ignores(std::string_view name, BodyCategory c) const {
    return ignores(c) || ignores_name(name);
  }

 private:
  std::vector<std::string> names_;
  unsigned categories_ = 0;
};

/// The first body that a swept base path runs into.
struct PathBlocker {
  std::string body;
  BodyCategory category = BodyCategory::Furniture;
  std::size_t segment = 0;  ///< the path segment (from `path[segment]` to `path[segment + 1]`)
  Pose2 pose;               ///< the first sampled base pose that collides
};

/// Collision geometry of the world in FCL, for collide / distance / free-configuration
/// queries.
///
/// The scene holds a current robot configuration (base pose and joints) and the objects the
/// grippers hold, each attached to its arm's TCP at a fixed offset: queries that place the
/// robot elsewhere move the held objects with it, test them against the world, and never
/// test them against their own place in the world. Contact counts as collision: a placement
/// resting exactly on a table collides with it, so lift placements by a millimetre or so.
///
/// Self-collision is tested between the link pairs that the robot's self-collision matrix
/// leaves checked (world/self_collision_matrix.hpp: adjacent, rigid, default, always- and
/// never-colliding pairs are off), after the scenario's `robot.self_collision` changes.
///
/// Queries are `const` but use scratch space: one scene is not to be queried from two
/// threads at once. The `RobotModel` must outlive the scene.
class CollisionScene {
 public:
  /// The robot's matrix from the process's cache (world/self_collision_cache.hpp), with
  /// `pairs` applied (throws WorldError for a pair naming an unknown link).
  explicit CollisionScene(const RobotModel& robot, const SelfCollisionPairs& pairs = {});
  /// With the matrix given (it must have the robot's links).
  CollisionScene(const RobotModel& robot, SelfCollisionMatrix self_pairs);
  ~CollisionScene();
  CollisionScene(const CollisionScene&) = delete;
  CollisionScene& operator=(const CollisionScene&) = delete;

  /// The link pairs self-collision queries test.
  const SelfCollisionMatrix& self_collision_pairs() const;

  // ---- contents (the simulation keeps these in sync) --------------------------------------

  /// Adds a body (names are unique; robot link names are reserved).
  void add_body(std::string_view name, BodyCategory category, std::vector<ShapePart> parts,
                const Eigen::Isometry3d& pose);
  void set_pose(std::string_view name, const Eigen::Isometry3d& pose);
  void remove_body(std::string_view name);
  bool has_body(std::string_view name) const;
  std::vector<std::string> body_names() const;
  /// The robot's current configuration (what `base_pose_free` and named robot-link queries
  /// use).
  void set_robot(const Pose2& base, const ArmJoints& q);
  const Pose2& robot_base() const;
  const ArmJoints& robot_joints() const;
  /// Object `name` moves with arm `arm`'s TCP at offset `tcp_to_object` in robot queries.
  void attach(std::string_view name, std::size_t arm, const Eigen::Isometry3d& tcp_to_object);
  void detach(std::string_view name);
  /// The object attached to `arm`, if any.
  std::optional<std::string> attached(std::size_t arm) const;

  // ---- queries ----------------------------------------------------------------------------

  /// Whether two bodies (any names, robot links as `robot/<link>` at the current
  /// configuration) touch or overlap.
  bool collide(std::string_view a, std::string_view b) const;
  /// The distance between two bodies' surfaces; 0 when they touch or overlap.
  double distance(std::string_view a, std::string_view b) const;

  /// The robot with its current joints at base pose `base` hits nothing (self-collision
  /// included) apart from `ignore`.
  bool base_pose_free(const Pose2& base, const IgnoreSet& ignore = {}) const;
  /// The robot at `base` with joints `q` (one vector per arm) hits nothing apart from
  /// `ignore`.
  bool robot_config_free(const Pose2& base, const ArmJoints& q, const IgnoreSet& ignore = {}) const;
  /// What the robot at (`base`, `q`) hits first: a body name, or `robot/<link>` for a
  /// self-collision; nullopt when free.
  std::optional<std::string> robot_config_collision(const Pose2& base, const ArmJoints& q,
                                                    const IgnoreSet& ignore = {}) const;
  /// The cheap half of the robot queries above: true only when the robot at (`base`, `q`)
  /// certainly hits nothing apart from `ignore`, because one convex body that holds every
  /// link and held object at `q` (their hull, grown by 0.1 mm) hits no world body and the
  /// robot at `q` is free of itself. False says nothing. The whole-robot queries
  /// (`base_pose_free`, `robot_config_free`, `robot_config_collision`, the path sweeps) ask it
  /// first once three of them in a row have had the same joints, and check link by link only
  /// when it is false: the answers are the same, a route's checks cost one narrow phase
  /// instead of one per link. Builds the body for `q` when it is not the one kept.
  bool robot_envelope_free(const Pose2& base, const ArmJoints& q,
                           const IgnoreSet& ignore = {}) const;
  /// Turns that broad phase off (or on again; it is on by default): for tests and benchmarks
  /// that compare it with the link-by-link checks.
  void set_envelope_broad_phase(bool enabled);
  /// What the robot with joints `q` (and the objects it holds) hits of itself, wherever it
  /// stands: `robot/<link>` of the first link touched; nullopt when free. No world body takes
  /// part, so the answer holds for every base pose.
  std::optional<std::string> self_collision(const ArmJoints& q) const;
  /// What arm `arm` hits at (`base`, `q`): the first body (or `robot/<link>`) that one of its
  /// links or the object it holds touches. Contacts among the rest of the robot and the world
  /// are left out, so this is the check for a motion of that arm alone, whatever the other
  /// arms rest on. Throws WorldError for an unknown arm.
  std::optional<std::string> arm_config_collision(std::size_t arm, const Pose2& base,
                                                  const ArmJoints& q,
                                                  const IgnoreSet& ignore = {}) const;
  /// `shape` at `pose` hits nothing apart from `ignore` (robot links included, at the
  /// current configuration, unless `BodyCategory::Robot` is ignored).
  bool shape_free(const Shape& shape, const Eigen::Isometry3d& pose,
                  const IgnoreSet& ignore = {}) const;
  /// Sweeps the robot (current joints, held objects attached) along the base path, sampled
  /// every `resolution` metres / `resolution` x 2.5 radians with the base's own
  /// interpolation (`interpolate` in base_path_follower.hpp), and returns the first body it
  /// would hit, or nullopt when the path is clear. To ask only for movable bodies (the
  /// planner's `path_clear`), ignore `BodyCategory::Furniture`.
  std::optional<PathBlocker> first_base_path_blocker(std::span<const Pose2> path,
                                                     const IgnoreSet& ignore = {},
                                                     double resolution = 0.02) const;
  /// The same sweep with the arms at `q` instead of where they are now: the planner asks
  /// whether a route is clear while an arm is still out, before the arms tuck for the drive.
  std::optional<PathBlocker> first_base_path_blocker(std::span<const Pose2> path,
                                                     const ArmJoints& q,
                                                     const IgnoreSet& ignore = {},
                                                     double resolution = 0.02) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pabt::world
