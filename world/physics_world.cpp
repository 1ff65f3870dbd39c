#include "world/physics_world.hpp"

#include <algorithm>
#include <limits>
#include <string>

#include <btBulletDynamicsCommon.h>

#include "world/mesh_loader.hpp"
#include "world/world_error.hpp"

namespace pabt::world {
namespace {

// Bullet's default collision margin (4 cm) rounds off the 5 cm objects of a tabletop scene;
// a few millimetres keeps contacts stable without visible rounding.
constexpr btScalar kMargin = 0.004f;
constexpr btScalar kHullMargin = 0.001f;

btVector3 bt(const Eigen::Vector3d& v) {
  return {static_cast<btScalar>(v.x()), static_cast<btScalar>(v.y()), static_cast<btScalar>(v.z())};
}
Eigen::Vector3d eigen(const btVector3& v) {
  return {v.x(), v.y(), v.z()};
}

btTransform bt(const Eigen::Isometry3d& t) {
  const Eigen::Quaterniond q(t.linear());
  return btTransform(btQuaternion(static_cast<btScalar>(q.x()), static_cast<btScalar>(q.y()),
                                  static_cast<btScalar>(q.z()), static_cast<btScalar>(q.w())),
                     bt(Eigen::Vector3d(t.translation())));
}
Eigen::Isometry3d eigen(const btTransform& t) {
  const btQuaternion q = t.getRotation();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  out.translation() = eigen(t.getOrigin());
  return out;
}

std::unique_ptr<btCollisionShape> make_shape(const Shape& s) {
  std::unique_ptr<btCollisionShape> shape;
  switch (s.type) {
    case ShapeType::Box:
      shape = std::make_unique<btBoxShape>(bt(Eigen::Vector3d(0.5 * s.size)));
      break;
    case ShapeType::Sphere:
      return std::make_unique<btSphereShape>(static_cast<btScalar>(s.radius));
    case ShapeType::Cylinder:
      shape = std::make_unique<btCylinderShapeZ>(btVector3(static_cast<btScalar>(s.radius),
                                                           static_cast<btScalar>(s.radius),
                                                           static_cast<btScalar>(0.5 * s.length)));
      break;
  }
  // The margin lies inside the shape (box and cylinder keep their outer size); it must stay
  // well below the smallest half extent.
  const double smallest = 0.5 * s.size.minCoeff();
  shape->setMargin(std::min(kMargin, static_cast<btScalar>(0.2 * smallest)));
  return shape;
}

// A mesh is its convex hull, as in the FCL scene. Bullet puts a hull's margin outside the
// corners: a thin one keeps the contact surface within a millimetre of the mesh.
std::unique_ptr<btCollisionShape> make_hull(const CollisionMesh& mesh) {
  auto hull = std::make_unique<btConvexHullShape>();
  for (const Eigen::Vector3d& v : mesh.hull_vertices)
    hull->addPoint(bt(v), /*recalculateLocalAabb=*/false);
  hull->recalcLocalAabb();
  hull->setMargin(kHullMargin);
  return hull;
}

std::unique_ptr<btCollisionShape> make_shape(const ShapePart& p) {
  return p.mesh ? make_hull(*p.mesh) : make_shape(p.shape);
}

struct Body {
  BodyDesc desc;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;  // children first, compound last
  std::unique_ptr<btRigidBody> rigid;
  btVector3 inertia{0, 0, 0};
};

struct ClosestDistance final : btCollisionWorld::ContactResultCallback {
  btScalar closest = std::numeric_limits<btScalar>::max();
  btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper*, int, int,
                           const btCollisionObjectWrapper*, int, int) override {
    closest = std::min(closest, cp.getDistance());
    return 0;
  }
};

}  // namespace

struct PhysicsWorld::Impl {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  std::vector<std::unique_ptr<Body>> bodies;               // index = BodyId; null once removed
  std::vector<std::unique_ptr<btFixedConstraint>> joints;  // index = JointId

  ~Impl() {
    for (auto& j : joints)
      if (j) world.removeConstraint(j.get());
    for (auto& b : bodies)
      if (b) world.removeRigidBody(b->rigid.get());
  }

  Body& body(BodyId id) const {
    if (id >= bodies.size() || !bodies[id])
      throw WorldError("physics: no body with id " + std::to_string(id));
    return *bodies[id];
  }
  btRigidBody& rigid(BodyId id) const { return *body(id).rigid; }

  // Moves a body out of the world's broadphase pairs so that contact manifolds cached for it
  // are rebuilt under the current filters (a collision switched off must not leave a stale
  // manifold that the solver still uses).
  void refresh_pairs(btRigidBody& b) {
    if (b.getBroadphaseHandle() == nullptr) return;
    broadphase.getOverlappingPairCache()->cleanProxyFromPairs(b.getBroadphaseHandle(), &dispatcher);
  }
};

PhysicsWorld::PhysicsWorld(const Eigen::Vector3d& gravity) : impl_(std::make_unique<Impl>()) {
  impl_->world.setGravity(bt(gravity));
}

PhysicsWorld::~PhysicsWorld() = default;

BodyId PhysicsWorld::add_ground(double friction) {
  auto body = std::make_unique<Body>();
  body->desc.kind = BodyKind::Static;
  body->desc.friction = friction;
  body->shapes.push_back(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0));
  btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, body->shapes.back().get());
  info.m_friction = static_cast<btScalar>(friction);
  info.m_rollingFriction = 0;
  body->rigid = std::make_unique<btRigidBody>(info);
  impl_->world.addRigidBody(body->rigid.get());
  impl_->bodies.push_back(std::move(body));
  return static_cast<BodyId>(impl_->bodies.size() - 1);
}

BodyId PhysicsWorld::add(const BodyDesc& desc) {
  if (desc.parts.empty()) throw WorldError("physics: a body needs at least one shape");
  auto body = std::make_unique<Body>();
  body->desc = desc;
  btCollisionShape* shape = nullptr;
  if (desc.parts.size() == 1 && desc.parts.front().local.isApprox(Eigen::Isometry3d::Identity())) {
    body->shapes.push_back(make_shape(desc.parts.front()));
    shape = body->shapes.back().get();
  } else {
    auto compound = std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/false);
    for (const ShapePart& p : desc.parts) {
      body->shapes.push_back(make_shape(p));
      compound->addChildShape(bt(p.local), body->shapes.back().get());
    }
    shape = compound.get();
    body->shapes.push_back(std::move(compound));
  }
  const bool dynamic = desc.kind == BodyKind::Dynamic;
  const btScalar mass = dynamic ? static_cast<btScalar>(desc.mass) : 0;
  if (dynamic) shape->calculateLocalInertia(mass, body->inertia);
  btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, shape, body->inertia);
  info.m_startWorldTransform = bt(desc.pose);
  info.m_friction = static_cast<btScalar>(desc.friction);
  info.m_rollingFriction = static_cast<btScalar>(desc.rolling_friction);
  info.m_spinningFriction = static_cast<btScalar>(desc.rolling_friction);
  info.m_restitution = static_cast<btScalar>(desc.restitution);
  body->rigid = std::make_unique<btRigidBody>(info);
  if (desc.kind == BodyKind::Kinematic) {
    // Bullet's kinematic pattern: mass 0 plus the kinematic flag, never deactivated (a sleeping
    // kinematic body would neither get velocities nor wake what it touches).
    body->rigid->setCollisionFlags(body->rigid->getCollisionFlags() |
                                   btCollisionObject::CF_KINEMATIC_OBJECT);
    body->rigid->setActivationState(DISABLE_DEACTIVATION);
  }
  impl_->world.addRigidBody(body->rigid.get());
  impl_->bodies.push_back(std::move(body));
  return static_cast<BodyId>(impl_->bodies.size() - 1);
}

void PhysicsWorld::remove(BodyId id) {
  btRigidBody& b = impl_->rigid(id);
  for (std::size_t j = 0; j < impl_->joints.size(); ++j) {
    auto& joint = impl_->joints[j];
    if (joint && (&joint->getRigidBodyA() == &b || &joint->getRigidBodyB() == &b))
      remove_joint(static_cast<JointId>(j));
  }
  // Wake what may rest on it (a sleeping body would float where the removed one was).
  for (auto& other : impl_->bodies)
    if (other && !other->rigid->isStaticOrKinematicObject()) other->rigid->activate(true);
  impl_->world.removeRigidBody(&b);
  impl_->bodies[id].reset();
}

bool PhysicsWorld::exists(BodyId id) const {
  return id < impl_->bodies.size() && impl_->bodies[id] != nullptr;
}

Eigen::Isometry3d PhysicsWorld::pose(BodyId id) const {
  return eigen(impl_->rigid(id).getWorldTransform());
}
Eigen::Vector3d PhysicsWorld::linear_velocity(BodyId id) const {
  return eigen(impl_->rigid(id).getLinearVelocity());
}
Eigen::Vector3d PhysicsWorld::angular_velocity(BodyId id) const {
  return eigen(impl_->rigid(id).getAngularVelocity());
}

void PhysicsWorld::teleport(BodyId id, const Eigen::Isometry3d& pose,
                            const Eigen::Vector3d& linear_velocity,
                            const Eigen::Vector3d& angular_velocity) {
  btRigidBody& b = impl_->rigid(id);
  const btTransform t = bt(pose);
  b.setWorldTransform(t);
  b.setInterpolationWorldTransform(t);
  b.setLinearVelocity(bt(linear_velocity));
  b.setAngularVelocity(bt(angular_velocity));
  b.setInterpolationLinearVelocity(bt(linear_velocity));
  b.setInterpolationAngularVelocity(bt(angular_velocity));
  b.clearForces();
  b.activate(true);
}

void PhysicsWorld::move_kinematic(BodyId id, const Eigen::Isometry3d& pose) {
  impl_->rigid(id).setWorldTransform(bt(pose));
}

void PhysicsWorld::set_kinematic(BodyId id, bool kinematic) {
  Body& body = impl_->body(id);
  btRigidBody& b = *body.rigid;
  if (b.isKinematicObject() == kinematic) return;
  // Bullet sorts bodies into static/dynamic lists and collision groups when they are added,
  // so a body changes kind by leaving the world and coming back.
  impl_->world.removeRigidBody(&b);
  if (kinematic) {
    b.setMassProps(0, btVector3(0, 0, 0));
    b.setCollisionFlags(b.getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    b.forceActivationState(DISABLE_DEACTIVATION);
  } else {
    b.setMassProps(static_cast<btScalar>(body.desc.mass), body.inertia);
    b.setCollisionFlags(b.getCollisionFlags() & ~btCollisionObject::CF_KINEMATIC_OBJECT);
    b.forceActivationState(ACTIVE_TAG);
  }
  b.updateInertiaTensor();
  b.setInterpolationWorldTransform(b.getWorldTransform());
  b.setLinearVelocity(btVector3(0, 0, 0));
  b.setAngularVelocity(btVector3(0, 0, 0));
  impl_->world.addRigidBody(&b);
  b.activate(true);
}

JointId PhysicsWorld::add_fixed_joint(BodyId parent, BodyId child) {
  btRigidBody& a = impl_->rigid(parent);
  btRigidBody& c = impl_->rigid(child);
  const btTransform in_parent = a.getWorldTransform().inverse() * c.getWorldTransform();
  auto joint = std::make_unique<btFixedConstraint>(a, c, in_parent, btTransform::getIdentity());
  impl_->world.addConstraint(joint.get(), /*disableCollisionsBetweenLinkedBodies=*/true);
  // A held object must not fall asleep: the gripper (kinematic) would move on without it.
  c.forceActivationState(DISABLE_DEACTIVATION);
  impl_->refresh_pairs(c);
  impl_->joints.push_back(std::move(joint));
  return static_cast<JointId>(impl_->joints.size() - 1);
}

void PhysicsWorld::remove_joint(JointId id) {
  if (!joint_exists(id)) throw WorldError("physics: no joint with id " + std::to_string(id));
  auto& joint = impl_->joints[id];
  btRigidBody& child = joint->getRigidBodyB();
  impl_->world.removeConstraint(joint.get());
  if (!child.isKinematicObject()) {
    child.forceActivationState(ACTIVE_TAG);
    child.activate(true);
  }
  impl_->refresh_pairs(child);
  joint.reset();
}

bool PhysicsWorld::joint_exists(JointId id) const {
  return id < impl_->joints.size() && impl_->joints[id] != nullptr;
}

void PhysicsWorld::ignore_collisions(BodyId a, BodyId b, bool ignore) {
  btRigidBody& ra = impl_->rigid(a);
  btRigidBody& rb = impl_->rigid(b);
  ra.setIgnoreCollisionCheck(&rb, ignore);
  rb.setIgnoreCollisionCheck(&ra, ignore);
  impl_->refresh_pairs(ra);
}

bool PhysicsWorld::in_contact(BodyId a, BodyId b, double tolerance) const {
  ClosestDistance result;
  result.m_closestDistanceThreshold = static_cast<btScalar>(tolerance);
  impl_->world.contactPairTest(&impl_->rigid(a), &impl_->rigid(b), result);
  return result.closest <= tolerance;
}

bool PhysicsWorld::sleeping(BodyId id) const {
  return impl_->rigid(id).getActivationState() == ISLAND_SLEEPING;
}

void PhysicsWorld::step(double dt) {
  // maxSubSteps = 0: one substep of exactly dt, no interpolation, no accumulated remainder.
  impl_->world.stepSimulation(static_cast<btScalar>(dt), 0);
}

void PhysicsWorld::hash_state(StateHasher& h) const {
  // Only the x, y, z lanes: the fourth float of a btVector3 is padding.
  const auto add = [&h](const btVector3& v) {
    h.add(v.x());
    h.add(v.y());
    h.add(v.z());
  };
  for (std::size_t i = 0; i < impl_->bodies.size(); ++i) {
    if (!impl_->bodies[i]) continue;
    const btRigidBody& b = *impl_->bodies[i]->rigid;
    h.add(static_cast<std::uint32_t>(i));
    const btTransform& t = b.getWorldTransform();
    for (int r = 0; r < 3; ++r)
      add(t.getBasis()[r]);
    add(t.getOrigin());
    add(b.getLinearVelocity());
    add(b.getAngularVelocity());
  }
}

}  // namespace pabt::world
