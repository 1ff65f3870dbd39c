#include "executive/render/scene_snapshot.hpp"

#include "world/robot_model.hpp"
#include "world/simulation.hpp"

namespace pabt::executive::render {

namespace {

Eigen::Isometry3d placed(const Eigen::Vector3d& position, const Eigen::Matrix3d& rotation) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() = position;
  p.linear() = rotation;
  return p;
}

// The charger is a disc on the floor; it has no height in the world, a thin one here.
constexpr double kChargerDrawnHeight = 0.01;

Item furniture_item(const world::FurnitureSpec& f) {
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(f.yaw, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(f.pitch, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(f.roll, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  const world::Shape box = world::Shape::box(f.size.x(), f.size.y(), f.size.z());
  return Item{"furniture", f.name, f.color, {Solid{box, placed(f.position, r), nullptr}}, "", ""};
}

Item region_item(const world::RegionSpec& r) {
  const Eigen::Vector3d size = r.max - r.min;
  const world::Shape box = world::Shape::box(size.x(), size.y(), size.z());
  const Solid s{box, placed(0.5 * (r.min + r.max), Eigen::Matrix3d::Identity()), nullptr};
  return Item{"region", r.name, world::Color{0.2f, 0.45f, 0.9f, 0.25f}, {s}, "", ""};
}

void add_robot(const world::Simulation& sim, SceneSnapshot& out) {
  const world::RobotModel& robot = sim.robot();
  out.robot = robot.name();
  out.base = sim.base_pose();
  for (const world::LinkModel& l : robot.links()) {
    if (l.collisions.empty()) continue;
    const Eigen::Isometry3d link = sim.link_pose(l.name);
    Item item{"link", l.name, world::Color{0.35f, 0.37f, 0.42f, 1.0f}, {}, "", ""};
    if (l.arm >= 0) item.arm = robot.arm(static_cast<std::size_t>(l.arm)).name;
    for (const world::LinkCollision& c : l.collisions)
      item.solids.push_back(Solid{c.shape, link * c.origin, c.mesh});
    out.items.push_back(std::move(item));
  }
  for (std::size_t a = 0; a < robot.arms().size(); ++a) {
    const world::ArmModel& arm = robot.arm(a);
    out.reach.push_back(ReachEnvelope{arm.name, robot.workspace_centre(a, out.base),
                                      arm.workspace_radius, sim.arm_broken(arm.name)});
  }
}

}  // namespace

SceneSnapshot snapshot_at(const Scenario& scenario, double time) {
  world::Simulation sim(scenario.world);
  // Stepped with nothing commanded: the robot stays where it starts.
  sim.advance(time);
  const world::SceneSpec& spec = sim.spec();
  SceneSnapshot out;
  out.scenario = scenario.name;
  out.time = sim.time();
  out.floor_min = spec.physics.floor_min;
  out.floor_max = spec.physics.floor_max;
  for (const world::FurnitureSpec& f : spec.furniture)
    out.items.push_back(furniture_item(f));
  for (const world::RegionSpec& r : spec.regions)
    out.items.push_back(region_item(r));
  if (spec.charger) {
    const Eigen::Vector3d at(spec.charger->position.x(), spec.charger->position.y(),
                             0.5 * kChargerDrawnHeight);
    const Solid disc{world::Shape::cylinder(spec.charger->radius, kChargerDrawnHeight),
                     placed(at, Eigen::Matrix3d::Identity()), nullptr};
    out.items.push_back(
        Item{"charger", spec.charger->name, world::Color{0.95f, 0.8f, 0.2f, 0.6f}, {disc}, "", ""});
  }
  for (const std::string& name : sim.object_names()) {
    const world::ObjectSpec& o = sim.object_spec(name);
    Item item{"object", name, o.color, {Solid{o.shape, sim.object_pose(name), nullptr}}, "", ""};
    if (auto arm = sim.holding_arm(name)) item.note = "held by " + *arm;
    out.items.push_back(std::move(item));
  }
  for (const world::MoverSpec& m : spec.movers) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = sim.mover_position(m.name);
    Item item{"mover", m.name, m.color, {Solid{m.shape, pose, nullptr}}, "", ""};
    if (!sim.mover_active(m.name)) item.note = "not moving";
    out.items.push_back(std::move(item));
    out.mover_paths.emplace_back(m.name, m.waypoints);
  }
  add_robot(sim, out);
  return out;
}

}  // namespace pabt::executive::render
