// Controllers: base and arm paths, blocking, halting, command ownership, charging, battery.

#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_scenes.hpp"
#include "world/simulation.hpp"

namespace pabt::world {
namespace {

using std::numbers::pi;
using testing::cube;
using ::testing::HasSubstr;
using testing::kFolded;
using testing::robot_scene;
using testing::run_command;
using testing::table;
using testing::wall_at_x;

SceneSpec driving_scene() {
  SceneSpec s = robot_scene();
  s.robot.arm_start = {{"arm", kFolded}};
  return s;
}

TEST(BaseController, FollowsThePathAndStopsExactlyAtTheGoal) {
  Simulation sim(driving_scene());
  const CommandId id = sim.follow_base_path({{1.0, 0.0, 0.0}, {1.0, 1.0, pi / 2}});
  sim.advance(1.0);
  EXPECT_NEAR(sim.base_pose().x, 0.5, 1e-9) << "0.5 m/s along the first segment";
  EXPECT_TRUE(sim.command_status(id).running());
  const CommandStatus st = run_command(sim, id);
  ASSERT_EQ(st.state, CommandState::Success) << st.message;
  // 1 m at 0.5 m/s, then 1 m while turning 90° (1.57 s at 1 rad/s, so translation sets the
  // pace): 4 s in all.
  EXPECT_NEAR(sim.time(), 4.0, 2 * sim.step_size());
  EXPECT_EQ(sim.base_pose(), (Pose2{1.0, 1.0, pi / 2}));
  sim.advance(1.0);
  EXPECT_EQ(sim.base_pose(), (Pose2{1.0, 1.0, pi / 2})) << "and stays there";
  // The robot's links went along.
  EXPECT_TRUE(sim.link_pose("base_link").isApprox(Pose2{1.0, 1.0, pi / 2}.to_isometry()));
}

TEST(BaseController, TurnRateLimitsAPureRotation) {
  Simulation sim(driving_scene());
  const CommandId id = sim.follow_base_path({{0.0, 0.0, pi / 2}}, {.max_turn_rate = 0.5});
  EXPECT_EQ(run_command(sim, id).state, CommandState::Success);
  EXPECT_NEAR(sim.time(), pi, 2 * sim.step_size());
}

TEST(BaseController, APathThroughAWallFailsBlocked_AndStopsBeforeTheWall) {
  SceneSpec s = driving_scene();
  s.furniture = {wall_at_x("wall", 1.5)};
  Simulation sim(s);
  const CommandId id = sim.follow_base_path({{3.0, 0.0, 0.0}});
  const CommandStatus st = run_command(sim, id);
  EXPECT_EQ(st.state, CommandState::Failure);
  EXPECT_EQ(st.reason, FailureReason::Blocked);
  EXPECT_THAT(st.message, HasSubstr("blocked by 'wall'"));
  // Stopped just short of touching the wall: free where it is, not a centimetre further.
  const Pose2 stopped = sim.base_pose();
  EXPECT_GT(stopped.x, 0.5);
  EXPECT_TRUE(sim.collision_scene().base_pose_free(stopped));
  EXPECT_FALSE(sim.collision_scene().base_pose_free({stopped.x + 0.01, 0.0, 0.0}));
  sim.advance(1.0);
  EXPECT_EQ(sim.base_pose(), stopped);
}

TEST(BaseController, TheFloorsEdgeIsAWall) {
  Simulation sim(driving_scene());  // floor from -5 to 5
  const CommandStatus st = run_command(sim, sim.follow_base_path({{6.0, 0.0, 0.0}}), 30.0);
  EXPECT_EQ(st.reason, FailureReason::Blocked);
  EXPECT_THAT(st.message, HasSubstr("'boundary/xmax'"));
  const Pose2 stopped = sim.base_pose();
  EXPECT_GT(stopped.x, 4.0);
  EXPECT_FALSE(sim.collision_scene().base_pose_free({stopped.x + 0.01, 0.0, 0.0}));
}

TEST(BaseController, AMoverCrossingThePathBlocksIt) {
  MoverSpec m;
  m.name = "person";
  m.shape = Shape::cylinder(0.2, 1.7);
  m.waypoints = {{1.5, -2.0, 0.85}, {1.5, 2.0, 0.85}};
  m.speed = 1.0;
  SceneSpec s = driving_scene();
  s.movers = {m};
  Simulation sim(s);
  const CommandStatus st = run_command(sim, sim.follow_base_path({{3.0, 0.0, 0.0}}));
  EXPECT_EQ(st.reason, FailureReason::Blocked);
  EXPECT_THAT(st.message, HasSubstr("'person'"));
}

TEST(BaseController, ABlockedPathNamesTheObstacle_AWallOrAMover) {
  SceneSpec with_wall = driving_scene();
  with_wall.furniture = {wall_at_x("wall", 1.5)};
  Simulation sim(with_wall);
  const CommandStatus st = run_command(sim, sim.follow_base_path({{3.0, 0.0, 0.0}}));
  ASSERT_EQ(st.reason, FailureReason::Blocked);
  EXPECT_EQ(st.obstacle, "wall");

  MoverSpec person;
  person.name = "person";
  person.shape = Shape::cylinder(0.2, 1.7);
  person.waypoints = {{1.5, 0.0, 0.85}};  // standing in the way
  SceneSpec with_person = driving_scene();
  with_person.movers = {person};
  Simulation crowded(with_person);
  const CommandStatus blocked = run_command(crowded, crowded.follow_base_path({{3.0, 0.0, 0.0}}));
  ASSERT_EQ(blocked.reason, FailureReason::Blocked);
  EXPECT_EQ(blocked.obstacle, "person");
}

TEST(BaseController, TheBaseCanBackOutOfAMoverThatRanIntoIt) {
  MoverSpec m;
  m.name = "cart";
  m.shape = Shape::box(0.3, 0.3, 0.3);
  m.waypoints = {{-2.0, 0.0, 0.15}, {-0.3, 0.0, 0.15}};  // ends overlapping the base's back
  m.speed = 1.0;
  SceneSpec s = driving_scene();
  s.movers = {m};
  Simulation sim(s);
  sim.advance(2.0);
  ASSERT_FALSE(sim.collision_scene().base_pose_free(sim.base_pose()));
  EXPECT_EQ(run_command(sim, sim.follow_base_path({{1.0, 0.0, 0.0}})).state, CommandState::Success);
  // But not further into it.
  EXPECT_EQ(run_command(sim, sim.follow_base_path({{-1.0, 0.0, 0.0}})).reason,
            FailureReason::Blocked);
}

TEST(BaseController, HaltingMidPathStopsTheRobotWhereItIs) {
  SceneSpec s = driving_scene();
  s.objects = {cube("cube", {0.9, 0.0, 0.025})};
  Simulation sim(s);
  const CommandId id = sim.follow_base_path({{2.0, 0.0, 0.0}});
  sim.advance(1.0);
  EXPECT_TRUE(sim.cancel(id));
  const CommandStatus st = sim.command_status(id);
  EXPECT_EQ(st.state, CommandState::Failure);
  EXPECT_EQ(st.reason, FailureReason::Cancelled);
  const Pose2 halted = sim.base_pose();
  EXPECT_NEAR(halted.x, 0.5, 1e-9);
  sim.advance(1.0);
  EXPECT_EQ(sim.base_pose(), halted);
  EXPECT_TRUE(sim.link_pose("base_link").isApprox(halted.to_isometry()));
  // At rest: the cube 0.15 m ahead of the base's front face is not disturbed.
  EXPECT_NEAR(sim.object_pose("cube").translation().x(), 0.9, 1e-3);
  EXPECT_FALSE(sim.cancel(id)) << "cancelling twice does nothing";
}

TEST(BaseController, ANewerCommandIsNotCancelledByCancellingTheOlderOne) {
  Simulation sim(driving_scene());
  const CommandId old_id = sim.follow_base_path({{2.0, 0.0, 0.0}});
  sim.advance(0.5);
  const CommandId new_id = sim.follow_base_path({{0.25, 1.0, 0.0}});
  EXPECT_NE(old_id, new_id);
  EXPECT_EQ(sim.command_status(old_id).state, CommandState::Failure);
  EXPECT_EQ(sim.command_status(old_id).reason, FailureReason::Preempted);
  EXPECT_FALSE(sim.cancel(old_id));
  EXPECT_TRUE(sim.command_status(new_id).running());
  EXPECT_EQ(run_command(sim, new_id).state, CommandState::Success);
  EXPECT_EQ(sim.base_pose(), (Pose2{0.25, 1.0, 0.0}));
}

TEST(BaseController, UnknownCommandIdsAreErrors) {
  Simulation sim(driving_scene());
  EXPECT_THROW(sim.command_status(42), WorldError);
  EXPECT_THROW(sim.cancel(kNoCommand), WorldError);
}

TEST(ArmController, ReachesItsWaypointsAtTheJointSpeedLimit) {
  Simulation sim(driving_scene());
  std::vector<double> target = kFolded;
  target[0] = 1.5;  // shoulder yaw, limit 1.5 rad/s
  const CommandStatus st = run_command(sim, sim.follow_arm_path("arm", {target}));
  ASSERT_EQ(st.state, CommandState::Success) << st.message;
  EXPECT_NEAR(sim.time(), 1.0, 2 * sim.step_size());
  EXPECT_EQ(sim.joint_positions("arm"), target);

  const double start = sim.time();
  EXPECT_EQ(run_command(sim, sim.follow_arm_path("arm", {kFolded}, 0.5)).state,
            CommandState::Success);
  EXPECT_NEAR(sim.time() - start, 3.0, 2 * sim.step_size()) << "capped at 0.5 rad/s";
  EXPECT_EQ(sim.joint_positions("arm"), kFolded);
  // The TCP went where FK says.
  EXPECT_TRUE(
      sim.tcp_pose("arm").isApprox(sim.robot().tcp_pose(0, kFolded, sim.base_pose()), 1e-12));
}

TEST(ArmController, MovingIntoTheTableFailsWithCollision) {
  SceneSpec s = robot_scene();
  s.furniture = {table("table", 0.9, 0.0, 0.3, {0.6, 0.8})};  // under the outstretched arm
  Simulation sim(s);
  ASSERT_TRUE(sim.collision_scene().base_pose_free(sim.base_pose()));
  const CommandStatus st = run_command(sim, sim.follow_arm_path("arm", {{0.0, 0.6, 0.0, 0.0}}));
  EXPECT_EQ(st.state, CommandState::Failure);
  EXPECT_EQ(st.reason, FailureReason::Collision);
  EXPECT_THAT(st.message, HasSubstr("would hit 'table'"));
  const double stopped = sim.joint_positions("arm")[1];
  EXPECT_GT(stopped, 0.0);
  EXPECT_LT(stopped, 0.6);
  EXPECT_TRUE(sim.collision_scene().base_pose_free(sim.base_pose()));
}

// A failed motion names what it would have hit in `CommandStatus::obstacle`, so that an action
// can tell a mover (which may pass) from furniture (which stays).
TEST(ArmController, ACollisionNamesTheObstacle_FurnitureOrAMover) {
  SceneSpec with_table = robot_scene();
  with_table.furniture = {table("table", 0.9, 0.0, 0.3, {0.6, 0.8})};  // under the outstretched arm
  Simulation sim(with_table);
  const CommandStatus st = run_command(sim, sim.follow_arm_path("arm", {{0.0, 0.6, 0.0, 0.0}}));
  ASSERT_EQ(st.reason, FailureReason::Collision);
  EXPECT_EQ(st.obstacle, "table");

  // The same box as a mover standing there (one waypoint: it never moves).
  MoverSpec cart;
  cart.name = "cart";
  cart.shape = Shape::box(0.6, 0.8, 0.3);
  cart.waypoints = {{0.9, 0.0, 0.15}};
  SceneSpec with_cart = robot_scene();
  with_cart.movers = {cart};
  Simulation moving(with_cart);
  const CommandStatus hit =
      run_command(moving, moving.follow_arm_path("arm", {{0.0, 0.6, 0.0, 0.0}}));
  ASSERT_EQ(hit.reason, FailureReason::Collision);
  EXPECT_THAT(hit.message, HasSubstr("would hit 'cart'"));
  EXPECT_EQ(hit.obstacle, "cart");
  EXPECT_GT(moving.joint_positions("arm")[1], 0.0) << "stopped on the way, not at the start";

  // Nothing in the way: no obstacle.
  const CommandStatus back = run_command(moving, moving.follow_arm_path("arm", {{0, 0, 0, 0}}));
  ASSERT_EQ(back.state, CommandState::Success) << back.message;
  EXPECT_EQ(back.obstacle, "");
}

// The arm starts outstretched (zero), as the motions below assume.
SceneSpec outstretched_scene() {
  SceneSpec s = robot_scene();
  s.robot.arm_start = {{"arm", {0.0, 0.0, 0.0, 0.0}}};
  return s;
}

TEST(ArmController, PitchingOntoTheBaseOrTheFloorFailsWithCollision) {
  Simulation sim(outstretched_scene());
  // Swung backwards over the base, then pitched down: the upper arm meets the base's top.
  const CommandStatus st =
      run_command(sim, sim.follow_arm_path("arm", {{2.9, 0.0, 0.0, 0.0}, {2.9, 1.0, 0.0, 0.0}}));
  EXPECT_EQ(st.reason, FailureReason::Collision);
  EXPECT_THAT(st.message, HasSubstr("'robot/"));
  EXPECT_NEAR(sim.joint_positions("arm")[1], 0.44, 0.05) << "where the base's edge is";

  // Pointing the outstretched arm down hits the floor before the upper arm meets the base.
  Simulation fresh(outstretched_scene());
  const CommandStatus down =
      run_command(fresh, fresh.follow_arm_path("arm", {{0.0, 1.6, 0.0, 0.0}}));
  EXPECT_EQ(down.reason, FailureReason::Collision);
  EXPECT_THAT(down.message, HasSubstr("would hit 'floor'"));
}

TEST(ArmController, AnotherArmRestingOnTheFloorDoesNotLetThisOneIntoIt) {
  // The right arm starts with its palm on the floor (an action halted at its grasp); the TCP
  // is 6 cm past the palm.
  SceneSpec s = robot_scene({}, "dual_arm.urdf");
  std::vector<double> on_floor;
  {
    const Simulation probe(s);
    const RobotModel& robot = probe.robot();
    const std::size_t right = robot.arm_index("right");
    const Eigen::Vector3d shoulder =
        robot.link(robot.arm(right).joints[0].link).joint_origin.translation();
    on_floor = testing::reach_down(robot, right, {}, {shoulder.x() + 0.35, shoulder.y(), -0.08});
  }
  s.robot.arm_start = {{"left", {0.0, 0.0, 0.0, 0.0}}, {"right", on_floor}};
  Simulation sim(s);
  ASSERT_EQ(sim.collision_scene().robot_config_collision(sim.base_pose(), sim.joints()),
            kFloorName);
  // The floor is touched already, but by the other arm: the left arm pointed down is stopped
  // by it all the same.
  const CommandStatus down = run_command(sim, sim.follow_arm_path("left", {{0.0, 1.6, 0.0, 0.0}}));
  EXPECT_EQ(down.reason, FailureReason::Collision);
  EXPECT_THAT(down.message, HasSubstr("would hit 'floor'"));
  // And the right arm may lift away from what it touches.
  std::vector<double> up = on_floor;
  up[1] -= 0.3;
  EXPECT_EQ(run_command(sim, sim.follow_arm_path("right", {up})).state, CommandState::Success);
}

TEST(ArmController, WaypointsOutsideTheLimitsOrOfTheWrongSizeAreUnreachable) {
  Simulation sim(robot_scene());
  const CommandStatus far = sim.command_status(sim.follow_arm_path("arm", {{0, 0, 3.0, 0}}));
  EXPECT_EQ(far.reason, FailureReason::Unreachable);
  EXPECT_THAT(far.message, HasSubstr("joint 'arm_elbow_pitch' = 3.000 is outside"));
  EXPECT_EQ(sim.command_status(sim.follow_arm_path("arm", {{0, 0, 0}})).reason,
            FailureReason::Unreachable);
  EXPECT_THROW(sim.follow_arm_path("left", {{0, 0, 0, 0}}), WorldError);
}

TEST(ArmController, ArmAndBaseAreSeparateActuators) {
  Simulation sim(driving_scene());
  const CommandId base = sim.follow_base_path({{1.0, 0.0, 0.0}});
  std::vector<double> target = kFolded;
  target[0] = 0.5;
  const CommandId arm = sim.follow_arm_path("arm", {target});
  EXPECT_TRUE(sim.command_status(base).running()) << "an arm command does not preempt the base";
  EXPECT_EQ(run_command(sim, arm).state, CommandState::Success);
  EXPECT_EQ(run_command(sim, base).state, CommandState::Success);
}

class Charging : public ::testing::Test {
 protected:
  SceneSpec scene(double initial) {
    SceneSpec s = driving_scene();
    s.charger = ChargerSpec{"dock", {0.0, 0.0}, 0.35};
    s.battery.initial = initial;
    return s;
  }
};

TEST_F(Charging, ChargesAtTheChargerUntilFull) {
  Simulation sim(scene(50.0));
  EXPECT_TRUE(sim.at_charger());
  const CommandId id = sim.charge();
  sim.advance(1.0);
  EXPECT_NEAR(sim.battery_level(), 70.0, 1e-9);
  EXPECT_TRUE(sim.command_status(id).running());
  const CommandStatus st = run_command(sim, id);
  EXPECT_EQ(st.state, CommandState::Success);
  EXPECT_NEAR(sim.time(), 2.5, 2 * sim.step_size());
  EXPECT_DOUBLE_EQ(sim.battery_level(), 100.0);
  EXPECT_DOUBLE_EQ(sim.battery_fraction(), 1.0);
}

TEST_F(Charging, AwayFromTheChargerFails_AndDrivingAwayPreemptsCharging) {
  Simulation sim(scene(50.0));
  const CommandId charge = sim.charge();
  sim.advance(0.5);
  const CommandId drive = sim.follow_base_path({{1.0, 0.0, 0.0}});
  EXPECT_EQ(sim.command_status(charge).reason, FailureReason::Preempted);
  run_command(sim, drive);
  EXPECT_FALSE(sim.at_charger());
  const CommandStatus st = sim.command_status(sim.charge());
  EXPECT_EQ(st.reason, FailureReason::NotAtCharger);
  EXPECT_THAT(st.message, HasSubstr("1.00 m from the charger"));
}

TEST_F(Charging, TheBatteryDrainsWithBaseAndArmMotion) {
  Simulation sim(scene(100.0));  // 1 per metre, 0.05 per radian
  run_command(sim, sim.follow_base_path({{2.0, 0.0, 0.0}}));
  EXPECT_NEAR(sim.battery_level(), 98.0, 1e-9);
  run_command(sim, sim.follow_base_path({{2.0, 0.0, 1.0}}));
  EXPECT_NEAR(sim.battery_level(), 98.0 - 0.05, 1e-9);
  std::vector<double> target = kFolded;
  target[0] = 1.0;
  target[3] = 1.3;
  run_command(sim, sim.follow_arm_path("arm", {target}));
  EXPECT_NEAR(sim.battery_level(), 98.0 - 0.05 - 0.1, 1e-9);
}

TEST_F(Charging, AnEmptyBatteryStopsTheRobot) {
  SceneSpec s = scene(1.5);
  s.charger.reset();
  Simulation sim(s);
  const CommandStatus st = run_command(sim, sim.follow_base_path({{3.0, 0.0, 0.0}}));
  EXPECT_EQ(st.reason, FailureReason::BatteryEmpty);
  EXPECT_NEAR(sim.base_pose().x, 1.5, 0.01) << "ran out after 1.5 m";
  EXPECT_EQ(sim.battery_level(), 0.0);
  EXPECT_EQ(sim.command_status(sim.follow_base_path({{0.0, 0.0, 0.0}})).reason,
            FailureReason::BatteryEmpty);
  EXPECT_EQ(sim.command_status(sim.follow_arm_path("arm", {kFolded})).reason,
            FailureReason::BatteryEmpty);
  EXPECT_EQ(sim.command_status(sim.charge()).reason, FailureReason::NotAtCharger);
}

}  // namespace
}  // namespace pabt::world
