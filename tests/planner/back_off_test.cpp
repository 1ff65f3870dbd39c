// back_off_pose: where the base steps, straight and without turning, before an arm tucks, when
// the tucked arm would touch furniture where the base stands. A board above the base's front
// (clear of the base, across the space the tucked arm takes) stands for the table edge that the
// held object hangs over in tests/scenarios/robust/tuck_beside_table.yaml.

#include <cmath>
#include <numbers>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "planner/manipulation/back_off.hpp"
#include "planner/manipulation/manipulation_context.hpp"
#include "world/simulation.hpp"

namespace pabt::planner::manipulation {
namespace {

world::FurnitureSpec box(std::string name, Eigen::Vector3d size, Eigen::Vector3d centre) {
  world::FurnitureSpec f;
  f.name = std::move(name);
  f.size = size;
  f.position = centre;
  return f;
}

// The robot at the origin facing +x, its arm tucked (the travel configuration), under a board
// from x = 0.1 to 0.7, `width` metres wide across y = 0, between 0.4 and 0.9 m high: the base
// (0.5 m square, 0.32 m high) is clear of it, the tucked arm is not.
world::SceneSpec under_a_board(double width) {
  world::SceneSpec s;
  s.base_dir = std::string(PABT_SOURCE_DIR) + "/scenarios";
  s.robot.urdf = "robots/single_arm.urdf";
  s.robot.arm_start = {{"arm", {0.0, -1.2, 2.4, 0.3}}};
  s.furniture = {box("board", {0.6, width, 0.5}, {0.4, 0.0, 0.65})};
  return s;
}

struct BackOff : ::testing::Test {
  void load(const world::SceneSpec& s) {
    spec = s;
    sim.emplace(spec);
    ctx.emplace(*sim, DomainParams{});
  }
  bool tuck_touches(const world::Pose2& at) {
    return sim->collision_scene()
        .arm_config_collision(0, at, ctx->checker().travel_configuration())
        .has_value();
  }
  world::SceneSpec spec;
  std::optional<world::Simulation> sim;
  std::optional<ManipulationContext> ctx;
};

TEST_F(BackOff, NothingWhenTheArmTucksWhereTheBaseStands) {
  world::SceneSpec s = under_a_board(0.4);
  s.furniture.clear();
  load(s);
  EXPECT_FALSE(back_off_pose(*ctx, 0).has_value());
}

TEST_F(BackOff, StepsStraightBackToTheNearestPoseWhereTheArmTucks) {
  load(under_a_board(2.0));  // too wide to leave sideways within kBackOffReach
  const world::Pose2 here = sim->base_pose();
  ASSERT_TRUE(tuck_touches(here)) << "the scene must put the tucked arm into the board";
  const auto to = back_off_pose(*ctx, 0);
  ASSERT_TRUE(to.has_value());
  EXPECT_DOUBLE_EQ(to->theta, here.theta) << "without turning";
  EXPECT_LT(to->x, here.x) << "straight back, away from what the arm reached for";
  EXPECT_NEAR(to->y, here.y, 1e-9);
  const double d = here.x - to->x;
  EXPECT_LE(d, kBackOffReach + 1e-9);
  EXPECT_FALSE(tuck_touches(*to));
  EXPECT_TRUE(tuck_touches({to->x + kBackOffStep, to->y, to->theta})) << "the nearest such pose";
}

TEST_F(BackOff, StepsAsideWhenAWallStandsBehindTheBase) {
  world::SceneSpec s = under_a_board(0.4);
  // 2 cm behind the base's back (x = -0.25), wide enough that backing at an angle hits it too.
  s.furniture.push_back(box("wall", {0.1, 3.0, 0.8}, {-0.32, 0.0, 0.4}));
  load(s);
  const auto to = back_off_pose(*ctx, 0);
  ASSERT_TRUE(to.has_value());
  EXPECT_NEAR(to->x, 0.0, 1e-9) << "sideways, along the wall";
  EXPECT_GT(std::abs(to->y), 0.0);
  EXPECT_FALSE(tuck_touches(*to));
}

TEST_F(BackOff, NothingWhenEveryMoveRunsIntoSomething) {
  world::SceneSpec s = under_a_board(0.4);
  s.furniture.push_back(box("wall_back", {0.1, 3.0, 0.8}, {-0.32, 0.0, 0.4}));
  s.furniture.push_back(box("wall_left", {3.0, 0.1, 0.8}, {0.0, 0.32, 0.4}));
  s.furniture.push_back(box("wall_right", {3.0, 0.1, 0.8}, {0.0, -0.32, 0.4}));
  load(s);
  EXPECT_FALSE(back_off_pose(*ctx, 0).has_value());
}

}  // namespace
}  // namespace pabt::planner::manipulation
