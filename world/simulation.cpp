// Simulation: building the world from a scene, stepping it, and the state queries. Control is
// in simulation_control.cpp, events and faults in simulation_events.cpp.

#include "world/simulation.hpp"

#include <cmath>

#include "world/default_tuck.hpp"
#include "world/geometry.hpp"
#include "world/scene_validation.hpp"
#include "world/simulation_impl.hpp"
#include "world/world_error.hpp"

namespace pabt::world {
namespace {

// Furniture and the floor have no friction field in the scene; a wooden/rubber-ish value.
constexpr double kStaticFriction = 0.8;
// Rolling resistance (metres, Bullet's units) of spheres and cylinders, so that a rolled ball
// stops after a few metres instead of rolling forever.
constexpr double kRollingFriction = 0.002;
constexpr double kBoundaryHeight = 1.0;
constexpr double kBoundaryThickness = 0.2;

std::unique_ptr<RobotModel> load_robot(const SceneSpec& spec) {
  const std::filesystem::path urdf =
      spec.robot.urdf.is_absolute() ? spec.robot.urdf : spec.base_dir / spec.robot.urdf;
  auto robot = std::make_unique<RobotModel>(RobotModel::load(urdf, spec.robot.options()));
  validate_scene(spec, *robot);
  return robot;
}

std::vector<ShapePart> parts_of(const std::vector<LinkCollision>& collisions) {
  std::vector<ShapePart> parts;
  for (const LinkCollision& c : collisions)
    parts.push_back({c.shape, c.origin, c.mesh});
  return parts;
}

}  // namespace

// ---- building -------------------------------------------------------------------------------

Simulation::Impl::Impl(const SceneSpec& s)
    : spec(s),
      dt(1.0 / s.physics.step_hz),
      robot(load_robot(s)),
      physics(s.physics.gravity),
      scene(*robot, s.robot.self_collision),
      commands(1 + 2 * robot->arms().size()),
      battery(s.battery),
      events(s.events),
      faults(s.faults, s.seed) {
  blocking_ignore_base.add(BodyCategory::Object).add(BodyCategory::Robot);
  blocking_ignore_arm.add(BodyCategory::Object);
  add_static_world();
  for (const MoverSpec& m : spec.movers)
    add_mover(m);
  for (const ObjectSpec& o : spec.objects)
    add_object(o);
  add_robot();
  if (const auto& held = spec.robot.initially_held) {
    const std::size_t a = robot->arm_index(held->first);
    const std::size_t i = object_index(held->second);
    // The object starts in the hand: centred on the TCP, keeping its yaw.
    const Eigen::Isometry3d tcp = link_poses[robot->arm(a).tcp_link];
    physics.teleport(objects[i].body, make_pose(tcp.translation(), objects[i].spec.yaw));
    hold(a, i);
  }
}

void Simulation::Impl::add_static_world() {
  ground = physics.add_ground(kStaticFriction);
  named_bodies.emplace(kFloorName, ground);
  const Eigen::Vector2d lo = spec.physics.floor_min;
  const Eigen::Vector2d hi = spec.physics.floor_max;
  const Eigen::Vector2d mid = 0.5 * (lo + hi);
  const Eigen::Vector2d extent = hi - lo;
  // In FCL the floor is a slab under z = 0 (FCL has no infinite plane that all shapes meet).
  scene.add_body(
      kFloorName, BodyCategory::Furniture,
      {{Shape::box(extent.x() + 4 * kBoundaryThickness, extent.y() + 4 * kBoundaryThickness, 1.0)}},
      make_pose({mid.x(), mid.y(), -0.5}));

  const auto add_static = [this](const std::string& name, const Shape& shape,
                                 const Eigen::Isometry3d& pose) {
    BodyDesc d;
    d.kind = BodyKind::Static;
    d.parts = {{shape}};
    d.pose = pose;
    d.friction = kStaticFriction;
    named_bodies.emplace(name, physics.add(d));
    scene.add_body(name, BodyCategory::Furniture, d.parts, pose);
  };
  for (const FurnitureSpec& f : spec.furniture)
    add_static(f.name, Shape::box(f.size.x(), f.size.y(), f.size.z()), furniture_pose(f));

  // The floor's edge is walled, so that nothing leaves the planning area: the base is blocked
  // there and a thrown ball bounces back.
  const double t = kBoundaryThickness, h = kBoundaryHeight;
  const std::string prefix(kBoundaryPrefix);
  add_static(prefix + "xmin", Shape::box(t, extent.y() + 2 * t, h),
             make_pose({lo.x() - t / 2, mid.y(), h / 2}));
  add_static(prefix + "xmax", Shape::box(t, extent.y() + 2 * t, h),
             make_pose({hi.x() + t / 2, mid.y(), h / 2}));
  add_static(prefix + "ymin", Shape::box(extent.x() + 2 * t, t, h),
             make_pose({mid.x(), lo.y() - t / 2, h / 2}));
  add_static(prefix + "ymax", Shape::box(extent.x() + 2 * t, t, h),
             make_pose({mid.x(), hi.y() + t / 2, h / 2}));
}

void Simulation::Impl::add_mover(const MoverSpec& m) {
  BodyDesc d;
  d.kind = BodyKind::Kinematic;
  d.parts = {{m.shape}};
  d.pose = make_pose(m.waypoints.front());
  d.friction = kStaticFriction;
  movers.push_back({m, MoverPath(m), physics.add(d), m.waypoints.front()});
  scene.add_body(m.name, BodyCategory::Mover, d.parts, d.pose);
}

std::size_t Simulation::Impl::add_object(const ObjectSpec& o) {
  BodyDesc d;
  d.kind = BodyKind::Dynamic;
  d.parts = {{o.shape}};
  d.pose = make_pose(o.position, o.yaw);
  d.mass = o.mass;
  d.friction = o.friction;
  d.rolling_friction = o.shape.type == ShapeType::Box ? 0.0 : kRollingFriction;
  const std::size_t index = objects.size();
  objects.push_back({o, physics.add(d), true});
  object_by_name[o.name] = index;
  scene.add_body(o.name, BodyCategory::Object, d.parts, d.pose);
  scene_dirty = true;
  return index;
}

void Simulation::Impl::remove_object(std::size_t index) {
  if (const auto arm = arm_holding(index)) release(*arm);
  std::erase_if(glides, [&](const Glide& g) { return g.object == index; });
  ObjectRecord& o = objects[index];
  physics.remove(o.body);
  scene.remove_body(o.spec.name);
  object_by_name.erase(o.spec.name);
  o.alive = false;
  scene_dirty = true;
}

void Simulation::Impl::add_robot() {
  const std::size_t arms = robot->arms().size();
  base = spec.robot.start;
  base.theta = wrap_angle(base.theta);
  q = start_joints(*robot, spec.robot.arm_start, [this](const ArmJoints& joints) {
    return scene.self_collision(joints).has_value();
  });
  gripper_opening.assign(arms, 1.0);
  finger_opening.assign(arms, 1.0);
  broken.assign(arms, 0);
  grasps.assign(arms, std::nullopt);
  arm_control.resize(arms);
  gripper_target.assign(arms, std::nullopt);
  robot->fk_all(base, q, link_poses, finger_opening);
  link_bodies.assign(robot->links().size(), std::nullopt);
  for (std::size_t l = 0; l < robot->links().size(); ++l) {
    const LinkModel& link = robot->link(l);
    if (link.collisions.empty()) continue;
    BodyDesc d;
    d.kind = BodyKind::Kinematic;
    d.parts = parts_of(link.collisions);
    d.pose = link_poses[l];
    d.friction = kStaticFriction;
    link_bodies[l] = physics.add(d);
    named_bodies.emplace(std::string(kRobotPrefix) + link.name, *link_bodies[l]);
  }
}

// ---- stepping -------------------------------------------------------------------------------

void Simulation::Impl::step() {
  fire_due_events();
  fire_due_faults();
  for (MoverRecord& m : movers) {
    m.previous = m.path.position();
    m.path.advance(now(), dt);
    physics.move_kinematic(m.body, make_pose(m.path.position()));
  }
  // The collision scene learns where the movers are only when a blocking check or a refresh
  // asks (updating FCL's tree every step is most of an idle step's cost otherwise).
  movers_in_scene_stale = !movers.empty();
  double metres = 0.0, radians = 0.0;
  advance_base(metres, radians);
  advance_arms(radians);
  if (robot_moved) pose_robot_bodies();
  battery.drain(metres, radians, dt);
  advance_grippers();
  advance_charging();
  advance_glides();
  physics.step(dt);
  ++steps;
}

void Simulation::Impl::pose_robot_bodies() {
  robot->fk_all(base, q, link_poses, finger_opening);
  for (std::size_t l = 0; l < link_bodies.size(); ++l)
    if (link_bodies[l]) physics.move_kinematic(*link_bodies[l], link_poses[l]);
  robot_moved = false;
}

void Simulation::Impl::place_movers_in_scene(bool previous) {
  for (const MoverRecord& m : movers)
    scene.set_pose(m.spec.name, make_pose(previous ? m.previous : m.path.position()));
  movers_in_scene_stale = previous;
}

void Simulation::Impl::advance_glides() {
  const double end_of_step = now() + dt;
  for (auto it = glides.begin(); it != glides.end();) {
    const BodyId body = objects[it->object].body;
    const double f =
        it->duration > 0.0 ? std::min(1.0, (end_of_step - it->start) / it->duration) : 1.0;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = (1 - f) * it->from.translation() + f * it->to.translation();
    pose.linear() = Eigen::Quaterniond(it->from.linear())
                        .slerp(f, Eigen::Quaterniond(it->to.linear()))
                        .toRotationMatrix();
    if (f < 1.0) {
      physics.move_kinematic(body, pose);
      ++it;
    } else {
      // Put down: dynamic again, at rest where the carrier left it.
      physics.teleport(body, it->to);
      physics.set_kinematic(body, false);
      it = glides.erase(it);
    }
  }
}

// ---- lookups --------------------------------------------------------------------------------

std::optional<std::size_t> Simulation::Impl::find_object(std::string_view name) const {
  const auto it = object_by_name.find(name);
  if (it == object_by_name.end()) return std::nullopt;
  return it->second;
}

std::size_t Simulation::Impl::object_index(std::string_view name) const {
  if (auto i = find_object(name)) return *i;
  throw WorldError("no object named '" + std::string(name) + "' (it may have been removed)");
}

std::size_t Simulation::Impl::mover_index(std::string_view name) const {
  for (std::size_t i = 0; i < movers.size(); ++i)
    if (movers[i].spec.name == name) return i;
  throw WorldError("no mover named '" + std::string(name) + "'");
}

const RegionSpec& Simulation::Impl::region(std::string_view name) const {
  for (const RegionSpec& r : spec.regions)
    if (r.name == name) return r;
  throw WorldError("no region named '" + std::string(name) + "'");
}

BodyId Simulation::Impl::body_of(std::string_view name) const {
  if (auto i = find_object(name)) return objects[*i].body;
  if (const auto it = named_bodies.find(name); it != named_bodies.end()) return it->second;
  for (const MoverRecord& m : movers)
    if (m.spec.name == name) return m.body;
  throw WorldError("no body named '" + std::string(name) + "'");
}

std::optional<std::size_t> Simulation::Impl::arm_holding(std::size_t object) const {
  for (std::size_t a = 0; a < grasps.size(); ++a)
    if (grasps[a] && grasps[a]->object == object && physics.joint_exists(grasps[a]->joint))
      return a;
  return std::nullopt;
}

void Simulation::Impl::refresh_scene() {
  if (!scene_dirty && scene_refreshed_at == steps) return;
  for (const ObjectRecord& o : objects)
    if (o.alive) scene.set_pose(o.spec.name, physics.pose(o.body));
  for (std::size_t a = 0; a < grasps.size(); ++a)
    if (grasps[a]) {
      const ObjectRecord& o = objects[grasps[a]->object];
      scene.attach(o.spec.name, a,
                   link_poses[robot->arm(a).tcp_link].inverse() * physics.pose(o.body));
    }
  if (movers_in_scene_stale) place_movers_in_scene(false);
  scene.set_robot(base, q);
  scene_refreshed_at = steps;
  scene_dirty = false;
}

// ---- the facade -----------------------------------------------------------------------------

Simulation::Simulation(const SceneSpec& spec) : impl_(std::make_unique<Impl>(spec)) {}
Simulation::~Simulation() = default;

void Simulation::step() {
  impl_->step();
}
void Simulation::step(std::size_t n) {
  for (std::size_t i = 0; i < n; ++i)
    impl_->step();
}
void Simulation::advance(double seconds) {
  step(static_cast<std::size_t>(std::llround(std::max(0.0, seconds) / impl_->dt)));
}
double Simulation::time() const {
  return impl_->now();
}
double Simulation::step_size() const {
  return impl_->dt;
}
std::uint64_t Simulation::step_count() const {
  return impl_->steps;
}

const SceneSpec& Simulation::spec() const {
  return impl_->spec;
}
const RobotModel& Simulation::robot() const {
  return *impl_->robot;
}

Pose2 Simulation::base_pose() const {
  return impl_->base;
}
const std::vector<double>& Simulation::joint_positions(std::string_view arm) const {
  return impl_->q[impl_->robot->arm_index(arm)];
}
const ArmJoints& Simulation::joints() const {
  return impl_->q;
}
Eigen::Isometry3d Simulation::tcp_pose(std::string_view arm) const {
  return impl_->link_poses[impl_->robot->arm(impl_->robot->arm_index(arm)).tcp_link];
}
Eigen::Isometry3d Simulation::link_pose(std::string_view link) const {
  return impl_->link_poses[impl_->robot->link_index(link)];
}
double Simulation::gripper_opening(std::string_view arm) const {
  return impl_->gripper_opening[impl_->robot->arm_index(arm)];
}
std::optional<std::string> Simulation::held_object(std::string_view arm) const {
  const auto& g = impl_->grasps[impl_->robot->arm_index(arm)];
  if (!g || !impl_->physics.joint_exists(g->joint)) return std::nullopt;
  return impl_->objects[g->object].spec.name;
}
std::optional<std::string> Simulation::holding_arm(std::string_view object) const {
  const auto i = impl_->find_object(object);
  if (!i) return std::nullopt;
  const auto a = impl_->arm_holding(*i);
  if (!a) return std::nullopt;
  return impl_->robot->arm(*a).name;
}
bool Simulation::arm_broken(std::string_view arm) const {
  return impl_->broken[impl_->robot->arm_index(arm)] != 0;
}
double Simulation::battery_level() const {
  return impl_->battery.level();
}
double Simulation::battery_fraction() const {
  return impl_->battery.fraction();
}
bool Simulation::at_charger() const {
  const auto& c = impl_->spec.charger;
  return c && (impl_->base.position() - c->position).norm() <= c->radius;
}
double Simulation::base_distance_to(const Pose2& p) const {
  return planar_distance(impl_->base, p);
}
double Simulation::base_distance_to(const Eigen::Vector3d& p) const {
  return (impl_->base.position() - p.head<2>()).norm();
}

bool Simulation::object_exists(std::string_view name) const {
  return impl_->find_object(name).has_value();
}
std::vector<std::string> Simulation::object_names() const {
  std::vector<std::string> out;
  for (const ObjectRecord& o : impl_->objects)
    if (o.alive) out.push_back(o.spec.name);
  return out;
}
const ObjectSpec& Simulation::object_spec(std::string_view name) const {
  return impl_->objects[impl_->object_index(name)].spec;
}
Eigen::Isometry3d Simulation::object_pose(std::string_view name) const {
  return impl_->physics.pose(impl_->objects[impl_->object_index(name)].body);
}
Eigen::Vector3d Simulation::object_velocity(std::string_view name) const {
  return impl_->physics.linear_velocity(impl_->objects[impl_->object_index(name)].body);
}
bool Simulation::in_region(std::string_view object, std::string_view region) const {
  const RegionSpec& r = impl_->region(region);
  return inside_box(object_pose(object).translation(), r.min, r.max);
}
bool Simulation::robot_in_region(std::string_view region) const {
  const RegionSpec& r = impl_->region(region);
  const Eigen::Vector2d p = impl_->base.position();
  return (p.array() >= r.min.head<2>().array()).all() &&
         (p.array() <= r.max.head<2>().array()).all();
}
const RegionSpec& Simulation::region(std::string_view name) const {
  return impl_->region(name);
}
std::vector<std::string> Simulation::mover_names() const {
  std::vector<std::string> out;
  for (const MoverRecord& m : impl_->movers)
    out.push_back(m.spec.name);
  return out;
}
Eigen::Vector3d Simulation::mover_position(std::string_view name) const {
  return impl_->movers[impl_->mover_index(name)].path.position();
}
bool Simulation::mover_active(std::string_view name) const {
  const MoverPath& p = impl_->movers[impl_->mover_index(name)].path;
  return p.active() && !p.finished();
}
bool Simulation::in_contact(std::string_view a, std::string_view b, double tolerance) const {
  return impl_->physics.in_contact(impl_->body_of(a), impl_->body_of(b), tolerance);
}
bool Simulation::fact_holds(const FactSpec& fact) const {
  return impl_->fact_holds(fact);
}

CommandStatus Simulation::command_status(CommandId id) const {
  return impl_->commands.status(id);
}

std::vector<Report> Simulation::drain_reports() {
  return impl_->reports.drain();
}

const CollisionScene& Simulation::collision_scene() {
  impl_->refresh_scene();
  return impl_->scene;
}

std::uint64_t Simulation::state_digest() const {
  const Impl& s = *impl_;
  StateHasher h;
  h.add(s.steps);
  s.physics.hash_state(h);
  h.add(s.base);
  for (const auto& arm : s.q)
    h.add(std::span<const double>(arm));
  h.add(std::span<const double>(s.gripper_opening));
  for (const auto& g : s.grasps)
    h.add(g ? static_cast<std::int64_t>(g->object) : std::int64_t{-1});
  h.add(std::span<const char>(s.broken));
  h.add(s.battery.level());
  for (const MoverRecord& m : s.movers) {
    h.add(m.path.position().x());
    h.add(m.path.position().y());
    h.add(m.path.position().z());
  }
  for (std::size_t i = 0; i < s.events.size(); ++i)
    h.add(s.events.fired(i));
  return h.digest();
}

}  // namespace pabt::world
