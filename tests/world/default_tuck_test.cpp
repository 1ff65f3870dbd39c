// An arm the scenario starts nowhere (`robot.arm_start` leaves it out) starts tucked over the
// base (world/default_tuck.hpp), not at the URDF's zero, which stretches it out in front.

#include <gtest/gtest.h>

#include <vector>

#include "test_scenes.hpp"
#include "world/simulation.hpp"

namespace pabt::world {
namespace {

using testing::robot_scene;

// The TCP's planar distance from the base's centre.
double tcp_reach(Simulation& sim, const std::string& arm) {
  return (sim.tcp_pose(arm).translation().head<2>() - sim.base_pose().position()).norm();
}

TEST(DefaultTuck, AnArmLeftOutStartsFoldedOverTheBaseFreeOfItselfAndTheFloor) {
  SceneSpec outstretched = robot_scene();
  outstretched.robot.arm_start = {{"arm", {0.0, 0.0, 0.0, 0.0}}};
  Simulation zero(outstretched);
  Simulation tucked(robot_scene());
  EXPECT_NE(tucked.joint_positions("arm"), zero.joint_positions("arm"));
  EXPECT_LT(tcp_reach(tucked, "arm"), 0.5 * tcp_reach(zero, "arm"))
      << "the TCP is pulled in over the base";
  EXPECT_FALSE(tucked.collision_scene().self_collision(tucked.joints()).has_value());
  EXPECT_FALSE(tucked.collision_scene()
                   .robot_config_collision(tucked.base_pose(), tucked.joints())
                   .has_value())
      << "touches neither itself nor the floor";
}

TEST(DefaultTuck, EveryArmLeftOutIsTuckedAndAGivenStartIsKept) {
  SceneSpec s = robot_scene({}, "dual_arm.urdf");
  const std::vector<double> given{0.3, -0.4, 0.5, 0.2};
  s.robot.arm_start = {{"right", given}};
  Simulation sim(s);
  EXPECT_EQ(sim.joint_positions("right"), given);
  EXPECT_NE(sim.joint_positions("left"), std::vector<double>(4, 0.0));
  EXPECT_FALSE(sim.collision_scene().self_collision(sim.joints()).has_value());
  const Simulation again(s);
  EXPECT_EQ(again.joint_positions("left"), sim.joint_positions("left")) << "deterministic";
}

}  // namespace
}  // namespace pabt::world
