#include "world/collision_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include "world/base_path_follower.hpp"
#include "world/convex_envelope.hpp"
#include "world/fcl_geometry.hpp"
#include "world/self_collision_cache.hpp"
#include "world/world_error.hpp"

namespace pabt::world {

std::string_view to_string(BodyCategory c) {
  switch (c) {
    case BodyCategory::Furniture:
      return "furniture";
    case BodyCategory::Object:
      return "object";
    case BodyCategory::Mover:
      return "mover";
    case BodyCategory::Robot:
      return "robot";
  }
  return "?";
}

namespace {

using Object = fcl::CollisionObjectd;
using Geometry = std::shared_ptr<fcl::CollisionGeometryd>;

/// One FCL object: a primitive of a body at a fixed offset in the body frame.
struct Part {
  Geometry geometry;
  Eigen::Isometry3d local;
  std::unique_ptr<Object> object;

  Part(Geometry g, const Eigen::Isometry3d& local_pose, const Eigen::Isometry3d& body_pose)
      : geometry(std::move(g)),
        local(local_pose),
        object(std::make_unique<Object>(geometry, body_pose * local)) {
    object->computeAABB();
  }
  Part(const ShapePart& p, const Eigen::Isometry3d& body_pose)
      : Part(make_fcl_geometry(p), p.local, body_pose) {}
  void place(const Eigen::Isometry3d& body_pose) {
    object->setTransform(body_pose * local);
    object->computeAABB();
  }
};

struct Body {
  std::string name;
  BodyCategory category;
  Eigen::Isometry3d pose;
  std::vector<Part> parts;  // in the broadphase tree, at `pose`
  // While attached to an arm: the held object's stand-in that robot queries move with the TCP
  // (the parts above stay where the object is in the world and are skipped).
  int attached_arm = -1;
  Eigen::Isometry3d tcp_to_object = Eigen::Isometry3d::Identity();
  std::vector<Part> carried;
};

struct RobotPart {
  int link;
  std::string name;  // robot/<link>
  Part part;
};

// The robot's envelope (`Impl::Envelope`) bounds its parts with this margin: far more than
// FCL's GJK tolerance, so that a part that touches a body within the narrow phase's precision
// leaves the envelope overlapping it, never just touching.
constexpr double kEnvelopeMargin = 1e-4;  // metres
// Robot queries in a row at one configuration before its envelope is built (see
// `Impl::envelope_clears`).
constexpr int kEnvelopeAfter = 3;

/// The envelope's FCL object, whose box in the world is set from the base pose: FCL's own for
/// a rotated convex body is the cube around its bounding sphere, which for a whole robot
/// reaches below the floor and sends every query to the narrow phase against it.
class EnvelopeObject : public Object {
 public:
  using Object::Object;
  /// Places the body at `base` (a pose in the plane) with the tight box of its base-frame box
  /// `local` turned by the base's heading.
  void place(const Pose2& base, const fcl::AABBd& local) {
    setTransform(base.to_isometry());
    const double c = std::cos(base.theta), s = std::sin(base.theta);
    fcl::AABBd box;
    bool first = true;
    for (const double x : {local.min_.x(), local.max_.x()})
      for (const double y : {local.min_.y(), local.max_.y()}) {
        const Eigen::Vector3d p(base.x + c * x - s * y, base.y + s * x + c * y, local.min_.z());
        if (first)
          box = fcl::AABBd(p);
        else
          box += p;
        first = false;
      }
    box.min_.z() = local.min_.z();
    box.max_.z() = local.max_.z();
    aabb = box;
  }
};

bool overlap(const Object& a, const Object& b) {
  return a.getAABB().overlap(b.getAABB());
}

bool narrow_collide(const Object& a, const Object& b) {
  if (!overlap(a, b)) return false;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(&a, &b, request, result);
  return result.isCollision();
}

double narrow_distance(const Object& a, const Object& b) {
  if (narrow_collide(a, b)) return 0.0;
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  fcl::distance(&a, &b, request, result);
  return std::max(0.0, result.min_distance);
}

// What a broadphase query against the world tree is looking for.
struct HitQuery {
  const IgnoreSet* ignore;
  const Body* skip;  // the carried object's own place in the world
  /// Robot queries leave out every held object's place in the world: a held object is
  /// tested where the query's configuration carries it (`Body::carried`), not where the
  /// gripper happens to hold it now.
  bool skip_held = false;
  const Body* hit = nullptr;
};

bool on_candidate(Object* o1, Object* o2, void* data) {
  auto& q = *static_cast<HitQuery*>(data);
  // One of the two is the query object (no user data); the other is a world body's part.
  Object* world = o1->getUserData() != nullptr ? o1 : o2;
  Object* query = world == o1 ? o2 : o1;
  const auto* body = static_cast<const Body*>(world->getUserData());
  if (body == nullptr || body == q.skip || q.ignore->ignores(body->name, body->category))
    return false;
  if (q.skip_held && body->attached_arm >= 0) return false;
  if (narrow_collide(*query, *world)) {
    q.hit = body;
    return true;  // stop
  }
  return false;
}

}  // namespace

struct CollisionScene::Impl {
  const RobotModel& robot;
  fcl::DynamicAABBTreeCollisionManagerd tree;
  std::map<std::string, std::unique_ptr<Body>, std::less<>> bodies;
  // The held bodies, in the order of `bodies` (by name): every robot query goes over them,
  // and walking all of `bodies` for them made each query linear in the number of objects.
  std::vector<Body*> held;
  mutable std::vector<RobotPart> robot_parts;  // placed at `posed_*`
  SelfCollisionMatrix self_pairs;              // which link pairs self-collision queries test
  Pose2 base;
  ArmJoints joints;
  // Scratch for queries (queries are const, see the class comment).
  mutable std::vector<Eigen::Isometry3d> link_poses;
  mutable Pose2 posed_base{1e300, 0, 0};  // the configuration `robot_parts` are placed at
  mutable ArmJoints posed_joints;
  mutable std::vector<double> opening, posed_opening;  // per arm, as `RobotModel::fk_all`

  // The broad phase of whole-robot queries at fixed joints (the base planner's validity, base
  // pose sampling, path sweeps): one convex body in the base frame that holds every link and
  // held object at joints `q`, and whether the robot at `q` is free of itself. Where the body
  // hits nothing and the robot is free of itself, every exact check would find nothing too
  // (each part lies inside the body, and self-collision does not depend on the base pose), so
  // the query answers free; otherwise it runs the exact checks. Answers never change, only
  // their cost: one narrow phase instead of one per link and the self-collision pairs.
  struct Envelope {
    ArmJoints q;
    std::uint64_t held_version = 0;
    std::unique_ptr<EnvelopeObject> body;  // null: the robot spans no volume
    fcl::AABBd local;                      // the body's box in the base frame
    bool self_free = false;
  };
  bool envelope_enabled = true;
  std::uint64_t held_version = 0;  // counts attaches and detaches (the envelope holds the held)
  mutable std::optional<Envelope> envelope;
  mutable ArmJoints streak_joints;  // the joints of the last robot queries, and how many in a row
  mutable int streak = 0;

  Impl(const RobotModel& r, SelfCollisionMatrix pairs)
      : robot(r), self_pairs(std::move(pairs)), joints(r.zero_joints()) {
    if (self_pairs.size() != robot.links().size())
      throw WorldError("collision scene: the self-collision matrix is for another robot");
    for (std::size_t l = 0; l < robot.links().size(); ++l)
      for (const LinkCollision& c : robot.link(l).collisions)
        robot_parts.push_back({static_cast<int>(l), std::string(kRobotPrefix) + robot.link(l).name,
                               Part({c.shape, c.origin, c.mesh}, Eigen::Isometry3d::Identity())});
    tree.setup();
  }

  bool allowed_pair(int a, int b) const {
    return !self_pairs.checked(static_cast<std::size_t>(a), static_cast<std::size_t>(b));
  }

  // Fingers close on a held object: an arm's hand is open (1) unless it holds something (0).
  void hand_openings(std::vector<double>& out) const {
    out.assign(robot.arms().size(), 1.0);
    for (const Body* body : held)
      if (body->attached_arm >= 0) out[static_cast<std::size_t>(body->attached_arm)] = 0.0;
  }

  void place_robot(const Pose2& b, const ArmJoints& q) const {
    hand_openings(opening);
    if (b == posed_base && q == posed_joints && opening == posed_opening) return;
    robot.fk_all(b, q, link_poses, opening);
    for (RobotPart& p : robot_parts)
      p.part.place(link_poses[p.link]);
    for (Body* body : held) {
      const Eigen::Isometry3d pose =
          link_poses[robot.arm(body->attached_arm).tcp_link] * body->tcp_to_object;
      for (Part& part : body->carried)
        part.place(pose);
    }
    posed_base = b;
    posed_joints = q;
    posed_opening = opening;
  }
  void invalidate_posed() { posed_base = Pose2{1e300, 0, 0}; }
  void forget_held(const Body& body) {
    std::erase(held, &body);
    ++held_version;
  }
  void note_held(Body& body) {
    forget_held(body);
    const auto at =
        std::find_if(held.begin(), held.end(), [&](const Body* b) { return b->name > body.name; });
    held.insert(at, &body);
  }

  Body& body(std::string_view name) const {
    const auto it = bodies.find(name);
    if (it == bodies.end())
      throw WorldError("collision scene: no body named '" + std::string(name) + "'");
    return *it->second;
  }

  // The first world body that `query` hits, skipping `skip` and what `ignore` says.
  const Body* world_hit(Object& query, const IgnoreSet& ignore, const Body* skip,
                        bool skip_held = false) const {
    HitQuery q{&ignore, skip, skip_held};
    tree.collide(&query, &q, on_candidate);
    return q.hit;
  }

  // The envelope at joints `q`: the one kept when it is for `q` and the same held objects; else,
  // built when `build_now` or when this is the `kEnvelopeAfter`-th robot query in a row at
  // `q`, null otherwise. Queries that move the joints (arm planning, IK checks) change `q`
  // every call and never pay for a hull; those that move only the base (a route's thousands of
  // checks) build it on their third.
  Envelope* envelope_at(const ArmJoints& q, bool build_now) const {
    if (envelope && envelope->held_version == held_version && envelope->q == q) return &*envelope;
    if (!build_now) {
      if (q != streak_joints) {
        streak_joints = q;
        streak = 0;
      }
      if (++streak < kEnvelopeAfter) return nullptr;
    }
    envelope = build_envelope(q);
    return &*envelope;
  }

  Envelope build_envelope(const ArmJoints& q) const {
    Envelope e;
    e.q = q;
    e.held_version = held_version;
    place_robot(Pose2{}, q);
    e.self_free = !self_hit(IgnoreSet{});
    std::vector<Eigen::Vector3d> points;
    for (const RobotPart& p : robot_parts)
      append_bounding_points(*p.part.object, points);
    for (const Body* body : held)
      for (const Part& part : body->carried)
        append_bounding_points(*part.object, points);
    const auto hull = convex_envelope(points, kEnvelopeMargin);
    if (!hull) return e;
    e.body = std::make_unique<EnvelopeObject>(
        make_fcl_geometry(ShapePart{Shape{}, Eigen::Isometry3d::Identity(), hull}));
    e.local = fcl::AABBd(hull->min, hull->max);
    return e;
  }

  // True when the robot at (`b`, `q`) certainly hits nothing apart from `ignore`: its envelope
  // hits no world body (held objects' places skipped, as `robot_hit` skips them) and, unless
  // `ignore` turns self-collision off, the robot at `q` is free of itself with nothing ignored
  // (ignoring more only leaves pairs out). False says nothing.
  bool envelope_clears(const Pose2& b, const ArmJoints& q, const IgnoreSet& ignore,
                       bool build_now = false) const {
    if (!envelope_enabled) return false;
    Envelope* e = envelope_at(q, build_now);
    if (e == nullptr || !e->body) return false;
    if (!e->self_free && !ignore.ignores(BodyCategory::Robot)) return false;
    e->body->place(b, e->local);
    return world_hit(*e->body, ignore, nullptr, true) == nullptr;
  }

  // Whether `link` takes part in a query narrowed to arm `only_arm` (-1: the whole robot).
  bool link_in_query(int link, int only_arm) const {
    return only_arm < 0 || robot.link(static_cast<std::size_t>(link)).arm == only_arm;
  }

  // `only_arm` >= 0 narrows the query to what that arm brings: its links and the object it
  // holds, against the world and against the rest of the robot. What the other links touch is
  // then left out: those links do not move in an arm's motion, so their contacts are not its
  // business (an arm halted on the floor must not keep the other arm from tucking).
  std::optional<std::string> robot_hit(const Pose2& b, const ArmJoints& q, const IgnoreSet& ignore,
                                       int only_arm = -1) const {
    if (only_arm < 0 && envelope_clears(b, q, ignore)) return std::nullopt;
    const auto in_query = [&](int link) { return link_in_query(link, only_arm); };
    place_robot(b, q);
    for (const RobotPart& p : robot_parts) {
      if (!in_query(p.link) || ignore.ignores_name(p.name)) continue;
      if (const Body* hit = world_hit(*p.part.object, ignore, nullptr, true)) return hit->name;
    }
    for (const Body* body : held) {
      if ((only_arm >= 0 && body->attached_arm != only_arm) ||
          ignore.ignores(body->name, body->category))
        continue;
      for (const Part& part : body->carried)
        if (const Body* hit = world_hit(*part.object, ignore, body, true)) return hit->name;
    }
    if (ignore.ignores(BodyCategory::Robot)) return std::nullopt;
    return self_hit(ignore, only_arm);
  }

  // The robot as last placed against itself: link pairs that the model does not allow to
  // touch, and held objects against the links of the other arms and the body. With
  // `only_arm` >= 0, only the pairs in which that arm's links or its held object take part.
  std::optional<std::string> self_hit(const IgnoreSet& ignore, int only_arm = -1) const {
    const auto in_query = [&](int link) { return link_in_query(link, only_arm); };
    for (std::size_t i = 0; i < robot_parts.size(); ++i)
      for (std::size_t j = i + 1; j < robot_parts.size(); ++j) {
        const RobotPart& a = robot_parts[i];
        const RobotPart& c = robot_parts[j];
        if ((!in_query(a.link) && !in_query(c.link)) || allowed_pair(a.link, c.link) ||
            ignore.ignores_name(a.name) || ignore.ignores_name(c.name))
          continue;
        if (narrow_collide(*a.part.object, *c.part.object)) return c.name;
      }
    // A held object against the robot itself, apart from the arm that holds it.
    for (const Body* body : held) {
      if (ignore.ignores(body->name, body->category)) continue;
      const bool body_in_query = only_arm < 0 || body->attached_arm == only_arm;
      for (const RobotPart& p : robot_parts) {
        if (robot.link(p.link).arm == body->attached_arm || ignore.ignores_name(p.name)) continue;
        if (!body_in_query && !in_query(p.link)) continue;
        for (const Part& part : body->carried)
          if (narrow_collide(*part.object, *p.part.object)) return p.name;
      }
    }
    return std::nullopt;
  }

  // Whether a world body that `ignore` does not skip comes near enough to `path` for the robot
  // in configuration `q` to touch it anywhere along it: a cheap test that never says no when
  // a sweep could hit. Whatever its heading, the robot stays within the disc around its base
  // point that holds its parts' and carried objects' boxes at the base frame's origin, and
  // the swept poses lie on the path's segments; a body's part is near when the centre of its
  // box is within that radius plus the box's half diagonal of a segment.
  bool body_near_path(std::span<const Pose2> path, const ArmJoints& q,
                      const IgnoreSet& ignore) const {
    place_robot(Pose2{}, q);
    double radius = 0.0;
    const auto grow = [&radius](const Object& o) {
      const fcl::AABBd& box = o.getAABB();
      for (const double x : {box.min_.x(), box.max_.x()})
        for (const double y : {box.min_.y(), box.max_.y()})
          radius = std::max(radius, std::hypot(x, y));
    };
    for (const RobotPart& p : robot_parts)
      grow(*p.part.object);
    for (const Body* body : held) {
      if (ignore.ignores(body->name, body->category)) continue;
      for (const Part& part : body->carried)
        grow(*part.object);
    }
    for (const auto& [name, body] : bodies) {
      // Held objects are tested where the configuration carries them (robot_hit skips their
      // place in the world), so their boxes are in `radius` above.
      if (body->attached_arm >= 0 || ignore.ignores(body->name, body->category)) continue;
      for (const Part& part : body->parts) {
        const fcl::AABBd& box = part.object->getAABB();
        const Eigen::Vector3d centre = box.center();
        const Pose2 at{centre.x(), centre.y(), 0.0};
        const double reach = radius + 0.5 * Eigen::Vector2d(box.width(), box.height()).norm();
        for (std::size_t s = 0; s < path.size(); ++s) {
          const Pose2& a = s == 0 ? path[0] : path[s - 1];
          if (distance_to_segment(at, a, path[s]) <= reach) return true;
        }
      }
    }
    return false;
  }

  // The FCL objects for a name: a world body's parts or a robot link's parts (placed at the
  // current configuration).
  std::vector<const Object*> objects_of(std::string_view name) const {
    std::vector<const Object*> out;
    if (name.starts_with(kRobotPrefix)) {
      place_robot(base, joints);
      for (const RobotPart& p : robot_parts)
        if (p.name == name) out.push_back(p.part.object.get());
      if (out.empty()) robot.link_index(name.substr(kRobotPrefix.size()));  // throws if unknown
      return out;
    }
    for (const Part& p : body(name).parts)
      out.push_back(p.object.get());
    return out;
  }
};

namespace {

SelfCollisionMatrix computed_with(const RobotModel& robot, const SelfCollisionPairs& pairs) {
  SelfCollisionMatrix m = *SelfCollisionCache::process().get(robot);
  m.apply(pairs);
  return m;
}

}  // namespace

CollisionScene::CollisionScene(const RobotModel& robot, const SelfCollisionPairs& pairs)
    : CollisionScene(robot, computed_with(robot, pairs)) {}

CollisionScene::CollisionScene(const RobotModel& robot, SelfCollisionMatrix self_pairs)
    : impl_(std::make_unique<Impl>(robot, std::move(self_pairs))) {}

const SelfCollisionMatrix& CollisionScene::self_collision_pairs() const {
  return impl_->self_pairs;
}

CollisionScene::~CollisionScene() = default;

void CollisionScene::add_body(std::string_view name, BodyCategory category,
                              std::vector<ShapePart> parts, const Eigen::Isometry3d& pose) {
  if (name.starts_with(kRobotPrefix) || impl_->bodies.contains(name))
    throw WorldError("collision scene: the name '" + std::string(name) + "' is taken");
  auto body = std::make_unique<Body>();
  body->name = name;
  body->category = category;
  body->pose = pose;
  for (const ShapePart& p : parts) {
    body->parts.emplace_back(p, pose);
    body->parts.back().object->setUserData(body.get());
    impl_->tree.registerObject(body->parts.back().object.get());
  }
  impl_->tree.setup();
  impl_->bodies.emplace(std::string(name), std::move(body));
}

void CollisionScene::set_pose(std::string_view name, const Eigen::Isometry3d& pose) {
  Body& body = impl_->body(name);
  if (body.pose.isApprox(pose, 0.0)) return;
  body.pose = pose;
  for (Part& p : body.parts) {
    p.place(pose);
    impl_->tree.update(p.object.get());
  }
}

void CollisionScene::remove_body(std::string_view name) {
  Body& body = impl_->body(name);
  for (Part& p : body.parts)
    impl_->tree.unregisterObject(p.object.get());
  impl_->forget_held(body);
  impl_->bodies.erase(impl_->bodies.find(name));
}

bool CollisionScene::has_body(std::string_view name) const {
  return impl_->bodies.contains(name);
}

std::vector<std::string> CollisionScene::body_names() const {
  std::vector<std::string> out;
  for (const auto& [name, body] : impl_->bodies)
    out.push_back(name);
  return out;
}

void CollisionScene::set_robot(const Pose2& base, const ArmJoints& q) {
  impl_->base = base;
  impl_->joints = q;
}

const Pose2& CollisionScene::robot_base() const {
  return impl_->base;
}
const ArmJoints& CollisionScene::robot_joints() const {
  return impl_->joints;
}

void CollisionScene::attach(std::string_view name, std::size_t arm,
                            const Eigen::Isometry3d& tcp_to_object) {
  Body& body = impl_->body(name);
  body.attached_arm = static_cast<int>(arm);
  impl_->note_held(body);
  body.tcp_to_object = tcp_to_object;
  body.carried.clear();
  // The stand-ins share the world parts' geometry; `place_robot` puts them at the TCP.
  for (const Part& p : body.parts)
    body.carried.emplace_back(p.geometry, p.local, Eigen::Isometry3d::Identity());
  impl_->invalidate_posed();
}

void CollisionScene::detach(std::string_view name) {
  Body& body = impl_->body(name);
  body.attached_arm = -1;
  impl_->forget_held(body);
  body.carried.clear();
}

std::optional<std::string> CollisionScene::attached(std::size_t arm) const {
  for (const Body* body : impl_->held)
    if (body->attached_arm == static_cast<int>(arm)) return body->name;
  return std::nullopt;
}

bool CollisionScene::collide(std::string_view a, std::string_view b) const {
  for (const Object* oa : impl_->objects_of(a))
    for (const Object* ob : impl_->objects_of(b))
      if (narrow_collide(*oa, *ob)) return true;
  return false;
}

double CollisionScene::distance(std::string_view a, std::string_view b) const {
  double d = std::numeric_limits<double>::infinity();
  for (const Object* oa : impl_->objects_of(a))
    for (const Object* ob : impl_->objects_of(b))
      d = std::min(d, narrow_distance(*oa, *ob));
  return d;
}

bool CollisionScene::base_pose_free(const Pose2& base, const IgnoreSet& ignore) const {
  return !impl_->robot_hit(base, impl_->joints, ignore);
}

bool CollisionScene::robot_config_free(const Pose2& base, const ArmJoints& q,
                                       const IgnoreSet& ignore) const {
  return !impl_->robot_hit(base, q, ignore);
}

std::optional<std::string> CollisionScene::robot_config_collision(const Pose2& base,
                                                                  const ArmJoints& q,
                                                                  const IgnoreSet& ignore) const {
  return impl_->robot_hit(base, q, ignore);
}

bool CollisionScene::robot_envelope_free(const Pose2& base, const ArmJoints& q,
                                         const IgnoreSet& ignore) const {
  return impl_->envelope_clears(base, q, ignore, true);
}

void CollisionScene::set_envelope_broad_phase(bool enabled) {
  impl_->envelope_enabled = enabled;
}

std::optional<std::string> CollisionScene::self_collision(const ArmJoints& q) const {
  impl_->place_robot(Pose2{}, q);
  return impl_->self_hit(IgnoreSet{});
}

std::optional<std::string> CollisionScene::arm_config_collision(std::size_t arm, const Pose2& base,
                                                                const ArmJoints& q,
                                                                const IgnoreSet& ignore) const {
  if (arm >= impl_->robot.arms().size())
    throw WorldError("collision scene: no arm " + std::to_string(arm));
  return impl_->robot_hit(base, q, ignore, static_cast<int>(arm));
}

bool CollisionScene::shape_free(const Shape& shape, const Eigen::Isometry3d& pose,
                                const IgnoreSet& ignore) const {
  Part probe({shape, Eigen::Isometry3d::Identity()}, pose);
  if (impl_->world_hit(*probe.object, ignore, nullptr)) return false;
  if (ignore.ignores(BodyCategory::Robot)) return true;
  impl_->place_robot(impl_->base, impl_->joints);
  for (const RobotPart& p : impl_->robot_parts)
    if (narrow_collide(*probe.object, *p.part.object)) return false;
  return true;
}

std::optional<PathBlocker> CollisionScene::first_base_path_blocker(std::span<const Pose2> path,
                                                                   const IgnoreSet& ignore,
                                                                   double resolution) const {
  return first_base_path_blocker(path, impl_->joints, ignore, resolution);
}

std::optional<PathBlocker> CollisionScene::first_base_path_blocker(std::span<const Pose2> path,
                                                                   const ArmJoints& q,
                                                                   const IgnoreSet& ignore,
                                                                   double resolution) const {
  // Self-collision cannot change along a base path (the joints stay put).
  IgnoreSet world_only = ignore;
  world_only.add(BodyCategory::Robot);
  // path_clear asks this every tick for the rest of a route: most often nothing lies near it.
  if (!impl_->body_near_path(path, q, world_only)) return std::nullopt;
  const double angular_resolution = 2.5 * resolution;
  for (std::size_t s = 0; s < path.size(); ++s) {
    const Pose2& a = s == 0 ? path[0] : path[s - 1];
    const Pose2& b = path[s];
    const double d = planar_distance(a, b);
    const double turn = std::abs(wrap_angle(b.theta - a.theta));
    const int samples = std::max(
        1, static_cast<int>(std::ceil(std::max(d / resolution, turn / angular_resolution))));
    for (int i = s == 0 ? 0 : 1; i <= samples; ++i) {
      const Pose2 pose = interpolate(a, b, static_cast<double>(i) / samples);
      if (auto hit = impl_->robot_hit(pose, q, world_only))
        return PathBlocker{*hit, impl_->body(*hit).category, s == 0 ? 0 : s - 1, pose};
    }
  }
  return std::nullopt;
}

}  // namespace pabt::world
