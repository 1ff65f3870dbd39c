// Simulation: what exogenous events and faults do to the world, and their reports.

#include <cmath>

#include "world/geometry.hpp"
#include "world/names.hpp"
#include "world/simulation.hpp"
#include "world/simulation_impl.hpp"
#include "world/text.hpp"

namespace pabt::world {
namespace {

std::string vec(const Eigen::Vector3d& v) {
  return format("(%.2f, %.2f, %.2f)", v.x(), v.y(), v.z());
}

std::string seconds(double s) {
  return format("%.2f s", s);
}

}  // namespace

void Simulation::Impl::report(Report::Type type, const std::string& name, std::string_view kind,
                              std::string description) {
  reports.push({now(), type, name, std::string(kind), std::move(description)});
}

bool Simulation::Impl::fact_holds(const FactSpec& f) const {
  using K = FactSpec::Kind;
  const auto object = find_object(f.object);
  switch (f.kind) {
    case K::Holding: {
      if (!object) return false;
      const auto arm = arm_holding(*object);
      return arm && (f.arm.empty() || robot->arm(*arm).name == f.arm);
    }
    case K::InRegion: {
      if (!object) return false;
      const RegionSpec& r = region(f.region);
      return inside_box(physics.pose(objects[*object].body).translation(), r.min, r.max);
    }
    case K::RobotInRegion: {
      const RegionSpec& r = region(f.region);
      return base.x >= r.min.x() && base.x <= r.max.x() && base.y >= r.min.y() &&
             base.y <= r.max.y();
    }
    case K::RobotNear:
      return object &&
             (base.position() - physics.pose(objects[*object].body).translation().head<2>())
                     .norm() <= f.distance;
    case K::BatteryBelow:
      return battery.level() < f.value;
    case K::MoverAt:
      return movers[mover_index(f.object)].path.last_waypoint() ==
             static_cast<int>(std::lround(f.value));
    case K::EventFired:
      return events.fired(f.event);
  }
  return false;
}

void Simulation::Impl::fire_due_events() {
  if (events.size() == 0) return;
  for (std::size_t i : events.due(now(), [this](const FactSpec& f) { return fact_holds(f); }))
    fire_event(events.event(i));
}

void Simulation::Impl::fire_event(const EventSpec& e) {
  using K = EventSpec::Kind;
  const auto object = find_object(e.target);
  std::string what;
  // Someone takes an object out of the gripper before doing anything else with it.
  const auto take_from_hand = [&](std::size_t i) {
    if (const auto arm = arm_holding(i)) {
      release(*arm);
      what += " (taken from arm " + quote(robot->arm(*arm).name) + ")";
    }
  };
  // Ends a glide in progress (the object becomes dynamic again).
  const auto stop_glide = [&](std::size_t i) {
    if (std::erase_if(glides, [&](const Glide& g) { return g.object == i; }) > 0)
      physics.set_kinematic(objects[i].body, false);
  };
  switch (e.kind) {
    case K::MoveObject:
    case K::TeleportObject:
      if (!object) {
        what = quote(e.target) + " does not exist; nothing moved";
        break;
      }
      take_from_hand(*object);
      stop_glide(*object);
      if (e.kind == K::TeleportObject || e.duration <= 0.0) {
        physics.teleport(objects[*object].body, make_pose(e.position, e.yaw));
        what = "put " + quote(e.target) + " at " + vec(e.position) + what;
      } else {
        const BodyId body = objects[*object].body;
        physics.set_kinematic(body, true);
        glides.push_back(
            {*object, physics.pose(body), make_pose(e.position, e.yaw), now(), e.duration});
        what = "carries " + quote(e.target) + " to " + vec(e.position) + " over " +
               seconds(e.duration) + what;
      }
      scene_dirty = true;
      break;
    case K::TakeHeldObject: {
      std::optional<std::size_t> arm;
      for (std::size_t a = 0; a < grasps.size() && !arm; ++a)
        if (grasps[a] && (e.target.empty() || (object && grasps[a]->object == *object))) arm = a;
      if (!arm) {
        what = "nothing to take: " + (e.target.empty() ? std::string("no gripper holds anything")
                                                       : quote(e.target) + " is not held");
        break;
      }
      const std::size_t taken = *release(*arm);
      physics.teleport(objects[taken].body, make_pose(e.position, e.yaw), e.velocity);
      what = "took " + quote(objects[taken].spec.name) + " from arm " +
             quote(robot->arm(*arm).name) +
             (e.velocity.isZero()
                  ? " and put it at " + vec(e.position)
                  : " and threw it from " + vec(e.position) + " at " + vec(e.velocity) + " m/s");
      break;
    }
    case K::AddObject:
      if (find_object(e.new_object.name)) {
        what = "not added: an object named " + quote(e.new_object.name) + " exists";
        break;
      }
      add_object(e.new_object);
      what = "added " + quote(e.new_object.name) + " at " + vec(e.new_object.position);
      break;
    case K::RemoveObject:
      if (!object) {
        what = quote(e.target) + " does not exist; nothing removed";
        break;
      }
      take_from_hand(*object);
      remove_object(*object);
      what = "removed " + quote(e.target) + what;
      break;
    case K::StartMover:
      movers[mover_index(e.target)].path.start();
      what = "mover " + quote(e.target) + " starts";
      break;
    case K::StopMover:
      movers[mover_index(e.target)].path.stop();
      what = "mover " + quote(e.target) + " stops at " +
             vec(movers[mover_index(e.target)].path.position());
      break;
    case K::SetBattery:
      battery.set(e.value);
      what = "battery set to " + std::to_string(battery.level());
      break;
  }
  report(Report::Type::Event, e.name, event_kind_name(e.kind), what);
}

void Simulation::Impl::fire_due_faults() {
  if (faults.size() == 0) return;
  for (std::size_t i : faults.arm_breaks_due(now())) {
    const FaultSpec& f = faults.fault(i);
    const std::size_t a = robot->arm_index(f.arm);
    broken[a] = 1;
    fail_arm_commands(a, FailureReason::Broken, "arm " + quote(f.arm) + " broke");
    // A broken arm goes limp: its gripper lets go of what it holds.
    const auto dropped = release(a);
    report(Report::Type::Fault, f.name, fault_kind_name(f.kind),
           "arm " + quote(f.arm) + " breaks" +
               (dropped ? " and drops " + quote(objects[*dropped].spec.name) : std::string()));
  }
  for (std::size_t a = 0; a < grasps.size(); ++a) {
    if (!grasps[a]) continue;
    const Grasp g = *grasps[a];
    const std::string& name = objects[g.object].spec.name;
    const int i = faults.slip_due(name, g.since, g.serial, now());
    if (i < 0) continue;
    release(a);
    report(Report::Type::Fault, faults.fault(i).name, fault_kind_name(FaultSpec::Kind::Slip),
           quote(name) + " slips out of arm " + quote(robot->arm(a).name) + " after " +
               seconds(now() - g.since));
  }
}

}  // namespace pabt::world
