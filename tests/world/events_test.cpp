// Exogenous events: each kind fires at its time (or some delay after its fact holds), changes
// the world as described, fires once, and is reported.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_scenes.hpp"
#include "world/simulation.hpp"

namespace pabt::world {
namespace {

using testing::ball;
using testing::cube;
using ::testing::HasSubstr;
using testing::kFolded;
using testing::robot_scene;
using testing::run_command;
using testing::run_until;

EventSpec at(double time, std::string name, EventSpec::Kind kind, std::string target = {}) {
  EventSpec e;
  e.name = std::move(name);
  e.kind = kind;
  e.at_time = time;
  e.target = std::move(target);
  return e;
}

EventSpec when(FactSpec fact, double delay, std::string name, EventSpec::Kind kind,
               std::string target = {}) {
  EventSpec e = at(0.0, std::move(name), kind, std::move(target));
  e.at_time.reset();
  e.when = std::move(fact);
  e.delay = delay;
  return e;
}

SceneSpec base_scene() {
  SceneSpec s = robot_scene();
  s.robot.arm_start = {{"arm", kFolded}};
  s.objects = {cube("cube", {2.0, 0.0, 0.025})};
  s.regions = {{"zone", {1.5, 1.5, 0.0}, {2.5, 2.5, 1.0}}};
  return s;
}

// Runs until the first report arrives (at most `max_seconds`) and returns it.
Report first_report(Simulation& sim, double max_seconds = 5.0) {
  std::vector<Report> got;
  run_until(
      sim,
      [&] {
        auto r = sim.drain_reports();
        got.insert(got.end(), r.begin(), r.end());
        return !got.empty();
      },
      max_seconds);
  EXPECT_EQ(got.size(), 1u);
  return got.empty() ? Report{} : got.front();
}

void expect_report(const Report& r, double time, double dt, std::string_view name,
                   std::string_view kind) {
  EXPECT_EQ(r.type, Report::Type::Event);
  EXPECT_EQ(r.name, name);
  EXPECT_EQ(r.kind, kind);
  // At the first step that starts at or after its time.
  EXPECT_GE(r.time, time - 1e-9);
  EXPECT_LE(r.time, time + dt + 1e-9);
}

TEST(Events, TeleportObject_PutsTheObjectThereAtItsTime) {
  SceneSpec s = base_scene();
  EventSpec e = at(0.5, "jump", EventSpec::Kind::TeleportObject, "cube");
  e.position = {2.0, 1.0, 0.5};
  s.events = {e};
  Simulation sim(s);
  sim.advance(0.45);
  EXPECT_TRUE(sim.drain_reports().empty());
  EXPECT_NEAR(sim.object_pose("cube").translation().y(), 0.0, 1e-3);
  const Report r = first_report(sim);
  expect_report(r, 0.5, sim.step_size(), "jump", "TeleportObject");
  EXPECT_EQ(r.description, "put 'cube' at (2.00, 1.00, 0.50)");
  EXPECT_NEAR(sim.object_pose("cube").translation().y(), 1.0, 1e-3);
  sim.advance(1.0);
  EXPECT_NEAR(sim.object_pose("cube").translation().z(), 0.025, 0.003) << "then it falls";
  sim.advance(1.0);
  EXPECT_TRUE(sim.drain_reports().empty()) << "an event fires once";
}

TEST(Events, MoveObject_GlidesItThereOverItsDuration) {
  SceneSpec s = base_scene();
  EventSpec e = at(0.25, "carry", EventSpec::Kind::MoveObject, "cube");
  e.position = {2.0, 1.0, 0.4};
  e.yaw = 0.5;
  e.duration = 1.0;
  s.events = {e};
  Simulation sim(s);
  const Report r = first_report(sim);
  expect_report(r, 0.25, sim.step_size(), "carry", "MoveObject");
  EXPECT_THAT(r.description, HasSubstr("carries 'cube' to (2.00, 1.00, 0.40) over 1.00 s"));
  sim.advance(0.5);  // halfway, carried (not falling)
  const Eigen::Vector3d mid = sim.object_pose("cube").translation();
  EXPECT_NEAR(mid.y(), 0.5, 0.02);
  EXPECT_NEAR(mid.z(), 0.2125, 0.01);
  // Just after the glide ends it is there (it starts to fall only now).
  run_until(
      sim, [&] { return sim.time() >= r.time + 1.0 + sim.step_size(); }, 1.0);
  const Eigen::Isometry3d end = sim.object_pose("cube");
  EXPECT_LT((end.translation() - Eigen::Vector3d(2.0, 1.0, 0.4)).norm(), 0.01);
  EXPECT_NEAR(yaw_of(end), 0.5, 0.01);
  sim.advance(1.0);
  EXPECT_NEAR(sim.object_pose("cube").translation().z(), 0.025, 0.003)
      << "put down in the air, it falls: dynamic again";
}

class HeldEvents : public ::testing::Test {
 protected:
  SceneSpec held_scene() {
    SceneSpec s = base_scene();
    s.robot.arm_start = {{"arm", {0.0, -0.3, 0.6, 0.0}}};
    s.robot.initially_held = {{"arm", "cube"}};
    return s;
  }
};

TEST_F(HeldEvents, TakeHeldObject_PutsItSomewhere) {
  SceneSpec s = held_scene();
  EventSpec e = at(0.5, "take", EventSpec::Kind::TakeHeldObject);
  e.position = {1.5, -1.0, 0.3};
  s.events = {e};
  Simulation sim(s);
  sim.advance(0.4);
  EXPECT_EQ(sim.held_object("arm"), "cube");
  const Report r = first_report(sim);
  expect_report(r, 0.5, sim.step_size(), "take", "TakeHeldObject");
  EXPECT_EQ(r.description, "took 'cube' from arm 'arm' and put it at (1.50, -1.00, 0.30)");
  EXPECT_FALSE(sim.held_object("arm"));
  EXPECT_LT((sim.object_pose("cube").translation() - e.position).norm(), 0.01);
  sim.advance(1.0);
  EXPECT_NEAR(sim.object_pose("cube").translation().z(), 0.025, 0.003);
}

TEST_F(HeldEvents, TakeHeldObject_ThrowsIt) {
  SceneSpec s = held_scene();
  EventSpec e = at(0.5, "throw", EventSpec::Kind::TakeHeldObject, "cube");
  e.position = {1.0, 0.0, 0.6};
  e.velocity = {0.0, 2.0, 1.0};
  s.events = {e};
  Simulation sim(s);
  const Report r = first_report(sim);
  EXPECT_THAT(r.description, HasSubstr("threw it from (1.00, 0.00, 0.60) at (0.00, 2.00, 1.00)"));
  sim.advance(0.2);
  const Eigen::Vector3d p = sim.object_pose("cube").translation();
  EXPECT_NEAR(p.y(), 0.4, 0.02) << "flying sideways at 2 m/s";
  EXPECT_NEAR(p.z(), 0.6 + 0.2 - 0.5 * 9.81 * 0.04, 0.02) << "on a ballistic arc";
  EXPECT_FALSE(sim.held_object("arm"));
}

TEST(Events, TakeHeldObject_WithNothingHeld_ChangesNothing) {
  SceneSpec s = base_scene();
  s.events = {at(0.1, "take", EventSpec::Kind::TakeHeldObject)};
  Simulation sim(s);
  const Report r = first_report(sim);
  EXPECT_EQ(r.description, "nothing to take: no gripper holds anything");
  EXPECT_NEAR(sim.object_pose("cube").translation().x(), 2.0, 1e-3);
}

TEST(Events, AddObject_AddsANewObject) {
  SceneSpec s = base_scene();
  EventSpec e = at(0.5, "drop_in", EventSpec::Kind::AddObject);
  e.new_object = ball("ball", {1.0, 1.0, 0.5}, 0.04);
  s.events = {e};
  Simulation sim(s);
  sim.advance(0.4);
  EXPECT_FALSE(sim.object_exists("ball"));
  EXPECT_EQ(first_report(sim).description, "added 'ball' at (1.00, 1.00, 0.50)");
  EXPECT_TRUE(sim.object_exists("ball"));
  EXPECT_EQ(sim.object_spec("ball").shape.type, ShapeType::Sphere);
  EXPECT_EQ(sim.object_names(), (std::vector<std::string>{"cube", "ball"}));
  EXPECT_TRUE(sim.collision_scene().has_body("ball"));
  sim.advance(1.0);
  EXPECT_NEAR(sim.object_pose("ball").translation().z(), 0.04, 0.003);
}

TEST(Events, AddObject_PutsARemovedObjectBackUnderItsName) {
  SceneSpec s = base_scene();
  EventSpec back = at(1.0, "put_back", EventSpec::Kind::AddObject);
  back.new_object = ball("cube", {-1.0, 2.0, 0.5}, 0.04);
  s.events = {at(0.5, "take", EventSpec::Kind::RemoveObject, "cube"), back};
  Simulation sim(s);
  EXPECT_EQ(first_report(sim).name, "take");
  EXPECT_FALSE(sim.object_exists("cube"));
  EXPECT_EQ(first_report(sim).description, "added 'cube' at (-1.00, 2.00, 0.50)");
  ASSERT_TRUE(sim.object_exists("cube"));
  EXPECT_EQ(sim.object_spec("cube").shape.type, ShapeType::Sphere) << "the new object's shape";
  EXPECT_TRUE(sim.collision_scene().has_body("cube"));
  sim.advance(1.0);
  EXPECT_NEAR(sim.object_pose("cube").translation().x(), -1.0, 1e-3);
}

TEST_F(HeldEvents, RemoveObject_RemovesIt_EvenFromTheHand) {
  SceneSpec s = held_scene();
  s.events = {at(0.5, "vanish", EventSpec::Kind::RemoveObject, "cube")};
  Simulation sim(s);
  EXPECT_EQ(first_report(sim).description, "removed 'cube' (taken from arm 'arm')");
  EXPECT_FALSE(sim.object_exists("cube"));
  EXPECT_FALSE(sim.held_object("arm"));
  EXPECT_TRUE(sim.object_names().empty());
  EXPECT_FALSE(sim.collision_scene().has_body("cube"));
  EXPECT_THROW(sim.object_pose("cube"), WorldError);
  sim.advance(0.5);  // the world goes on without it
}

TEST(Events, StartAndStopMover) {
  SceneSpec s = base_scene();
  MoverSpec m;
  m.name = "cart";
  m.shape = Shape::box(0.3, 0.3, 0.3);
  m.waypoints = {{-2.0, 2.0, 0.15}, {2.0, 2.0, 0.15}};
  m.speed = 1.0;
  m.active = false;
  s.movers = {m};
  s.events = {at(1.0, "go", EventSpec::Kind::StartMover, "cart"),
              at(2.0, "halt", EventSpec::Kind::StopMover, "cart")};
  Simulation sim(s);
  sim.advance(0.9);
  EXPECT_FALSE(sim.mover_active("cart"));
  EXPECT_DOUBLE_EQ(sim.mover_position("cart").x(), -2.0);
  expect_report(first_report(sim), 1.0, sim.step_size(), "go", "StartMover");
  EXPECT_TRUE(sim.mover_active("cart"));
  sim.advance(0.5);
  EXPECT_NEAR(sim.mover_position("cart").x(), -1.5, 0.01);
  const Report stop = first_report(sim);
  expect_report(stop, 2.0, sim.step_size(), "halt", "StopMover");
  EXPECT_THAT(stop.description, HasSubstr("mover 'cart' stops at (-1.0"));
  const double stopped = sim.mover_position("cart").x();
  sim.advance(1.0);
  EXPECT_EQ(sim.mover_position("cart").x(), stopped);
  EXPECT_FALSE(sim.mover_active("cart"));
}

TEST(Events, SetBattery) {
  SceneSpec s = base_scene();
  EventSpec e = at(0.5, "drain", EventSpec::Kind::SetBattery);
  e.value = 20.0;
  s.events = {e};
  Simulation sim(s);
  sim.advance(0.4);
  EXPECT_EQ(sim.battery_level(), 100.0);
  expect_report(first_report(sim), 0.5, sim.step_size(), "drain", "SetBattery");
  EXPECT_EQ(sim.battery_level(), 20.0);
}

// ---- events triggered by facts ----------------------------------------------------------------

TEST(FactEvents, HoldingTriggersAfterItsDelay) {
  // The gripper closes on the cube (holding from ~0.4 s); 0.3 s later someone takes it.
  SceneSpec s = robot_scene();
  const RobotModel robot = RobotModel::load(s.robot.urdf);
  const Eigen::Vector3d at_tcp{0.6, 0.0, 0.025};
  s.robot.arm_start = {{"arm", testing::reach_down(robot, 0, {}, at_tcp)}};
  s.objects = {cube("cube", at_tcp)};
  FactSpec holding;
  holding.kind = FactSpec::Kind::Holding;
  holding.object = "cube";
  EventSpec e = when(holding, 0.3, "snatch", EventSpec::Kind::TakeHeldObject);
  e.position = {1.0, 1.0, 0.025};
  s.events = {e};
  Simulation sim(s);
  run_command(sim, sim.close_gripper("arm"));
  ASSERT_EQ(sim.held_object("arm"), "cube");
  const double grasped = sim.time();
  const Report r = first_report(sim);
  expect_report(r, grasped + 0.3, sim.step_size(), "snatch", "TakeHeldObject");
  EXPECT_FALSE(sim.held_object("arm"));
}

TEST(FactEvents, InRegionTriggers) {
  SceneSpec s = base_scene();
  EventSpec move = at(0.5, "into_zone", EventSpec::Kind::TeleportObject, "cube");
  move.position = {2.0, 2.0, 0.025};
  FactSpec in_zone;
  in_zone.kind = FactSpec::Kind::InRegion;
  in_zone.object = "cube";
  in_zone.region = "zone";
  EventSpec react = when(in_zone, 0.25, "noticed", EventSpec::Kind::SetBattery);
  react.value = 50.0;
  s.events = {move, react};
  Simulation sim(s);
  EXPECT_FALSE(sim.in_region("cube", "zone"));
  first_report(sim);
  EXPECT_TRUE(sim.in_region("cube", "zone"));
  const double moved = sim.time();
  const Report r = first_report(sim);
  expect_report(r, moved + 0.25, sim.step_size(), "noticed", "SetBattery");
  EXPECT_EQ(sim.battery_level(), 50.0);
}

TEST(FactEvents, RobotNearBatteryBelowAndRobotInRegionTrigger) {
  SceneSpec s = base_scene();
  s.battery.initial = 10.0;  // drains 1 per metre
  FactSpec near;
  near.kind = FactSpec::Kind::RobotNear;
  near.object = "cube";
  near.distance = 1.0;
  FactSpec low;
  low.kind = FactSpec::Kind::BatteryBelow;
  low.value = 8.5;
  FactSpec in_zone;
  in_zone.kind = FactSpec::Kind::RobotInRegion;
  in_zone.region = "zone";
  MoverSpec m;
  m.name = "cart";
  m.waypoints = {{-4, -4, 0.15}};
  s.movers = {m};
  s.events = {when(near, 0.0, "near", EventSpec::Kind::StartMover, "cart"),
              when(low, 0.0, "low", EventSpec::Kind::StopMover, "cart"),
              when(in_zone, 0.0, "arrived", EventSpec::Kind::StopMover, "cart")};
  Simulation sim(s);
  // 1.2 m towards the cube, 2 m to the left, then 0.8 m into the zone, at 0.5 m/s.
  const CommandId id = sim.follow_base_path({{1.2, 0.0, 0.0}, {1.2, 2.0, 0.0}, {2.0, 2.0, 0.0}});
  std::vector<std::pair<std::string, double>> fired;
  while (sim.command_status(id).running()) {
    sim.step();
    for (const Report& r : sim.drain_reports())
      fired.emplace_back(r.name, r.time);
  }
  ASSERT_EQ(fired.size(), 3u);
  EXPECT_EQ(fired[0].first, "near");
  EXPECT_NEAR(fired[0].second, 2.0, 0.01) << "at x = 1.0, 1 m from the cube";
  EXPECT_EQ(fired[1].first, "low");
  EXPECT_NEAR(fired[1].second, 3.0, 0.01) << "after 1.5 m";
  EXPECT_EQ(fired[2].first, "arrived");
  EXPECT_NEAR(fired[2].second, 2.4 + 4.0 + 0.6, 0.01) << "at x = 1.5, the zone's edge";
}

TEST(FactEvents, EventFiredTriggersAnotherEvent) {
  SceneSpec s = base_scene();
  FactSpec removed;
  removed.kind = FactSpec::Kind::EventFired;
  removed.event = "take";
  EventSpec back = when(removed, 2.0, "put_back", EventSpec::Kind::AddObject);
  back.new_object = ball("cube", {-1.0, 2.0, 0.5}, 0.04);
  FactSpec put_back;
  put_back.kind = FactSpec::Kind::EventFired;
  put_back.event = "put_back";
  EventSpec drain = when(put_back, 0.0, "drain", EventSpec::Kind::SetBattery);
  drain.value = 5.0;
  // Listed before the event it waits for: it fires one step after it.
  s.events = {drain, at(0.5, "take", EventSpec::Kind::RemoveObject, "cube"), back};
  Simulation sim(s);
  std::vector<std::pair<std::string, double>> fired;
  while (fired.size() < 3 && sim.time() < 5.0) {
    sim.step();
    for (const Report& r : sim.drain_reports())
      fired.emplace_back(r.name, r.time);
  }
  ASSERT_EQ(fired.size(), 3u);
  EXPECT_EQ(fired[0].first, "take");
  EXPECT_EQ(fired[1].first, "put_back");
  EXPECT_NEAR(fired[1].second, fired[0].second + 2.0, sim.step_size() + 1e-9);
  EXPECT_EQ(fired[2].first, "drain");
  EXPECT_NEAR(fired[2].second, fired[1].second + sim.step_size(), 1e-9);
  EXPECT_EQ(sim.battery_level(), 5.0);
  EXPECT_TRUE(sim.object_exists("cube"));
}

TEST(FactEvents, MoverAtWaypointTriggers) {
  SceneSpec s = base_scene();
  MoverSpec m;
  m.name = "cart";
  m.shape = Shape::sphere(0.1);
  m.waypoints = {{-3.0, 3.0, 0.1}, {-2.0, 3.0, 0.1}, {-2.0, 4.0, 0.1}};
  m.speed = 1.0;
  s.movers = {m};
  FactSpec reached;
  reached.kind = FactSpec::Kind::MoverAt;
  reached.object = "cart";
  reached.value = 1;
  s.events = {when(reached, 0.0, "corner", EventSpec::Kind::StopMover, "cart")};
  Simulation sim(s);
  expect_report(first_report(sim), 1.0, 2 * sim.step_size(), "corner", "StopMover");
  sim.advance(1.0);
  EXPECT_LT((sim.mover_position("cart") - Eigen::Vector3d(-2.0, 3.0, 0.1)).norm(), 0.01);
}

}  // namespace
}  // namespace pabt::world
