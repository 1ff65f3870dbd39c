// The FCL mirror of the world: it agrees with Bullet on contact, and answers the planner's
// validity queries (free base poses and configurations, placements, swept base paths).

#include <numbers>

#include <gtest/gtest.h>

#include <cmath>

#include "test_scenes.hpp"
#include "world/geometry.hpp"
#include "world/simulation.hpp"

namespace pabt::world {
namespace {

using std::numbers::pi;
using testing::cube;
using testing::kFolded;
using testing::reach_down;
using testing::robot_scene;
using testing::table;
using testing::wall_at_x;

ObjectSpec object(std::string name, Shape shape, Eigen::Vector3d position, double yaw = 0.0) {
  ObjectSpec o;
  o.name = std::move(name);
  o.shape = shape;
  o.position = position;
  o.yaw = yaw;
  return o;
}

// Pairs of bodies, each pair in the air on its own spot, either overlapping by a few
// millimetres or apart by a centimetre or more.
struct Placement {
  std::string label;
  Shape a;
  Eigen::Vector3d a_at;
  double a_yaw;
  Shape b;
  Eigen::Vector3d b_offset;  // from a
  double b_yaw;
  bool touching;
};

std::vector<Placement> placements() {
  const Shape box = Shape::box(0.1, 0.1, 0.1);
  const Shape flat = Shape::box(0.3, 0.2, 0.04);
  const Shape sphere = Shape::sphere(0.05);
  const Shape can = Shape::cylinder(0.04, 0.12);
  const double d45 = pi / 4;
  const double corner = 0.05 * std::sqrt(2.0);  // half diagonal of a 0.1 box
  return {
      {"box_box_overlap", box, {}, 0, box, {0.095, 0, 0}, 0, true},
      {"box_box_gap", box, {}, 0, box, {0.11, 0, 0}, 0, false},
      {"box_box_stacked_overlap", box, {}, 0, box, {0.02, 0.03, 0.095}, 0.3, true},
      {"box_box_stacked_gap", box, {}, 0, box, {0.02, 0.03, 0.11}, 0.3, false},
      {"rotated_corner_overlap", box, {}, d45, box, {corner + 0.045, 0, 0}, 0, true},
      {"rotated_corner_gap", box, {}, d45, box, {corner + 0.06, 0, 0}, 0, false},
      {"sphere_box_overlap", sphere, {}, 0, box, {0.095, 0, 0}, 0, true},
      {"sphere_box_gap", sphere, {}, 0, box, {0.11, 0, 0}, 0, false},
      {"sphere_box_edge_gap", sphere, {}, 0, box, {0.09, 0.09, 0}, 0, false},
      {"sphere_sphere_overlap", sphere, {}, 0, sphere, {0.06, 0.07, 0.0}, 0, true},
      {"sphere_sphere_gap", sphere, {}, 0, sphere, {0.08, 0.07, 0.0}, 0, false},
      {"can_box_overlap", can, {}, 0, box, {0.085, 0, 0}, 0.4, true},
      {"can_box_gap", can, {}, 0, box, {0.1, 0.0, 0}, 0, false},
      {"can_on_flat_overlap", can, {}, 0, flat, {0.05, 0, -0.075}, 0.2, true},
      {"can_on_flat_gap", can, {}, 0, flat, {0.05, 0, -0.09}, 0.2, false},
      {"can_sphere_overlap", can, {}, 0, sphere, {0.0, 0.0, 0.105}, 0, true},
      {"can_sphere_gap", can, {}, 0, sphere, {0.0, 0.0, 0.12}, 0, false},
      {"can_can_overlap", can, {}, 0, can, {0.075, 0.0, 0.02}, 0, true},
      {"can_can_gap", can, {}, 0, can, {0.09, 0.0, 0.02}, 0, false},
  };
}

TEST(CollisionScene, AgreesWithBulletOnContact) {
  SceneSpec s = robot_scene({-3.0, -3.0, 0.0});
  const auto cases = placements();
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Placement& p = cases[i];
    const Eigen::Vector3d at(-2.0 + 0.6 * (i % 8), 0.5 * (i / 8), 1.5);
    s.objects.push_back(object(p.label + "/a", p.a, at, p.a_yaw));
    s.objects.push_back(object(p.label + "/b", p.b, at + p.b_offset, p.b_yaw));
  }
  // Furniture and robot links take part too: a tilted board, and a cube at the gripper.
  FurnitureSpec board;
  board.name = "board";
  board.size = {0.4, 0.4, 0.02};
  board.position = {2.0, 2.0, 1.0};
  board.pitch = 0.3;
  s.furniture = {board};
  const Eigen::Vector3d on_board = furniture_pose(board) * Eigen::Vector3d(0.1, 0.0, 0.01 + 0.045);
  const Eigen::Vector3d off_board = furniture_pose(board) * Eigen::Vector3d(-0.1, 0, 0.01 + 0.06);
  s.objects.push_back(object("on_board", Shape::sphere(0.05), on_board));
  s.objects.push_back(object("off_board", Shape::sphere(0.05), off_board));
  Simulation probe(robot_scene({-3.0, -3.0, 0.0}));
  const Eigen::Vector3d palm = probe.link_pose("arm_gripper") * Eigen::Vector3d(0.03, 0, 0);
  s.objects.push_back(cube("in_palm", palm + Eigen::Vector3d(0, 0, 0.04)));  // 5 mm overlap
  s.objects.push_back(cube("over_palm", palm + Eigen::Vector3d(0, 0, 0.06)));

  Simulation sim(s);  // not stepped: everything is where it was put
  const CollisionScene& scene = sim.collision_scene();
  int touching = 0;
  for (const Placement& p : cases) {
    const std::string a = p.label + "/a", b = p.label + "/b";
    EXPECT_EQ(scene.collide(a, b), p.touching) << p.label << " (FCL)";
    EXPECT_EQ(sim.in_contact(a, b, 0.0), p.touching) << p.label << " (Bullet)";
    touching += p.touching;
  }
  EXPECT_GT(touching, 5);
  EXPECT_LT(touching, static_cast<int>(cases.size()) - 5);
  for (const auto& [name, expected] :
       std::vector<std::pair<std::string, bool>>{{"on_board", true}, {"off_board", false}}) {
    EXPECT_EQ(scene.collide(name, "board"), expected) << name;
    EXPECT_EQ(sim.in_contact(name, "board", 0.0), expected) << name;
  }
  for (const auto& [name, expected] :
       std::vector<std::pair<std::string, bool>>{{"in_palm", true}, {"over_palm", false}}) {
    EXPECT_EQ(scene.collide(name, "robot/arm_gripper"), expected) << name;
    EXPECT_EQ(sim.in_contact(name, "robot/arm_gripper", 0.0), expected) << name;
  }
}

TEST(CollisionScene, DistanceBetweenBodies) {
  SceneSpec s = robot_scene({-3.0, -3.0, 0.0});
  s.objects = {cube("a", {0.0, 0.0, 0.025}), cube("b", {0.3, 0.0, 0.025})};
  Simulation sim(s);
  EXPECT_NEAR(sim.collision_scene().distance("a", "b"), 0.25, 1e-6);
  EXPECT_EQ(sim.collision_scene().distance("a", "a"), 0.0);
  EXPECT_THROW(sim.collision_scene().distance("a", "nope"), WorldError);
}

TEST(CollisionScene, BasePoseFree_SeesWallsAndObjects_AndHonoursIgnoreSets) {
  SceneSpec s = robot_scene();
  s.robot.arm_start = {{"arm", kFolded}};
  s.furniture = {wall_at_x("wall", 1.5)};
  s.objects = {cube("cube", {-1.0, 0.0, 0.025})};
  Simulation sim(s);
  const CollisionScene& scene = sim.collision_scene();
  EXPECT_TRUE(scene.base_pose_free({0.0, 0.0, 0.0}));
  EXPECT_FALSE(scene.base_pose_free({1.1, 0.0, 0.0}));
  EXPECT_TRUE(scene.base_pose_free({1.1, 0.0, 0.0}, {"wall"}));
  EXPECT_TRUE(scene.base_pose_free({1.1, 0.0, 0.0}, IgnoreSet().add(BodyCategory::Furniture)));
  // Turned around, the folded arm points away from the wall: the base alone fits closer.
  EXPECT_TRUE(scene.base_pose_free({1.1, 0.0, pi}));
  EXPECT_FALSE(scene.base_pose_free({-1.0, 0.0, 0.0}));
  EXPECT_TRUE(scene.base_pose_free({-1.0, 0.0, 0.0}, {"cube"}));
  EXPECT_TRUE(scene.base_pose_free({-1.0, 0.0, 0.0}, IgnoreSet().add(BodyCategory::Object)));
  EXPECT_EQ(scene.robot_config_collision({1.1, 0.0, 0.0}, sim.joints()), "wall");
  EXPECT_FALSE(scene.base_pose_free({4.9, 0.0, 0.0})) << "the floor's edge";
}

TEST(CollisionScene, RobotConfigFree_ChecksTheArmsAndSelfCollision) {
  SceneSpec s = robot_scene();
  s.furniture = {table("table", 0.9, 0.0, 0.3, {0.6, 0.8})};
  Simulation sim(s);
  const CollisionScene& scene = sim.collision_scene();
  const Pose2 here = sim.base_pose();
  EXPECT_TRUE(scene.robot_config_free(here, {{0.0, 0.0, 0.0, 0.0}}));
  EXPECT_EQ(scene.robot_config_collision(here, {{0.0, 0.3, 0.0, 0.0}}), "table");
  EXPECT_TRUE(scene.robot_config_free(here, {{pi / 2, 0.3, 0.0, 0.0}})) << "beside the table";
  // Turned backwards and pitched down onto the base: a self-collision, named as a robot link.
  const ArmJoints folded_in{{2.9, 0.5, 0.0, 0.0}};
  const auto self = scene.robot_config_collision(here, folded_in);
  ASSERT_TRUE(self);
  EXPECT_EQ(self->rfind("robot/", 0), 0u) << *self;
  EXPECT_TRUE(scene.robot_config_free(here, folded_in, IgnoreSet().add(BodyCategory::Robot)));
  // Joint values of the wrong shape are an error, not a silent answer.
  EXPECT_THROW(scene.robot_config_free(here, {{0.0, 0.0}}), WorldError);
}

TEST(CollisionScene, DualArm_ArmsCanCollideWithEachOther) {
  Simulation sim(robot_scene({}, "dual_arm.urdf"));
  const CollisionScene& scene = sim.collision_scene();
  EXPECT_TRUE(scene.robot_config_free({}, sim.joints()));
  // Left arm swung 90° to the right lies across the right arm.
  const auto hit = scene.robot_config_collision({}, {{-pi / 2, 0, 0, 0}, {0, 0, 0, 0}});
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->rfind("robot/", 0), 0u);
}

TEST(CollisionScene, SelfCollision_SeesTheRobotAndWhatItHoldsAndNothingElse) {
  SceneSpec s = robot_scene({}, "dual_arm.urdf");
  s.objects = {cube("cube", {3.0, 3.0, 0.025})};
  s.robot.initially_held = {{"right", "cube"}};
  // A wall right through the robot: it is no part of the robot's own contacts.
  s.furniture = {table("wall", 0.0, 0.0, 0.4, {0.1, 3.0})};
  Simulation sim(s);
  const CollisionScene& scene = sim.collision_scene();
  ASSERT_TRUE(scene.robot_config_collision(sim.base_pose(), sim.joints()).has_value());
  EXPECT_FALSE(scene.self_collision(sim.joints())) << "the wall is not the robot";
  const auto crossed = scene.self_collision({{-pi / 2, 0, 0, 0}, {0, 0, 0, 0}});
  ASSERT_TRUE(crossed);
  EXPECT_EQ(crossed->rfind("robot/", 0), 0u) << *crossed;
  // The held cube goes with the right hand: tucked, it touches a left arm reaching across the
  // robot's front (where the left arm broke in arm_failure seed 17), which the right arm's own
  // links clear.
  const ArmJoints left_across_right_tucked{{-0.815, 0.136, 0.171, 0.615}, {0.0, -1.2, 2.4, 0.3}};
  EXPECT_TRUE(scene.self_collision(left_across_right_tucked).has_value());
  s.robot.initially_held.reset();
  Simulation empty_handed(s);
  EXPECT_FALSE(empty_handed.collision_scene().self_collision(left_across_right_tucked));
}

TEST(CollisionScene, ArmConfigCollision_AsksOnlyWhatThatArmBrings) {
  Simulation sim(robot_scene({}, "dual_arm.urdf"));
  const RobotModel& robot = sim.robot();
  const CollisionScene& scene = sim.collision_scene();
  const std::size_t left = robot.arm_index("left"), right = robot.arm_index("right");
  // The right palm pressed onto the floor ahead of its shoulder (the TCP is 6 cm past the
  // palm, so 8 cm "under" the floor); the left arm as it starts.
  ArmJoints q = sim.joints();
  const Eigen::Vector3d shoulder =
      robot.link(robot.arm(right).joints[0].link).joint_origin.translation();
  q[right] = reach_down(robot, right, {}, {shoulder.x() + 0.35, shoulder.y(), -0.08});
  EXPECT_EQ(scene.robot_config_collision({}, q), kFloorName);
  EXPECT_EQ(scene.arm_config_collision(right, {}, q), kFloorName);
  EXPECT_FALSE(scene.arm_config_collision(left, {}, q))
      << "the right arm's contact is not the left arm's business";
  // Across the arms both arms are asked: the left arm swung over the right one hits it.
  ArmJoints crossed = sim.joints();
  crossed[left] = {-pi / 2, 0, 0, 0};
  crossed[right] = {0, 0, 0, 0};
  for (const std::size_t arm : {left, right}) {
    const auto hit = scene.arm_config_collision(arm, {}, crossed);
    ASSERT_TRUE(hit) << "arm " << arm;
    EXPECT_EQ(hit->rfind("robot/", 0), 0u) << *hit;
  }
  EXPECT_THROW(scene.arm_config_collision(2, {}, q), WorldError);
}

TEST(CollisionScene, ShapeFree_ForPlacements) {
  SceneSpec s = robot_scene();
  s.furniture = {table("table", 1.5, 0.0, 0.4)};
  s.objects = {cube("cube", {1.6, 0.2, 0.425})};
  Simulation sim(s);
  sim.advance(0.5);
  const CollisionScene& scene = sim.collision_scene();
  const Shape box = Shape::box(0.05, 0.05, 0.05);
  EXPECT_TRUE(scene.shape_free(box, make_pose({1.4, -0.1, 0.426})));
  EXPECT_FALSE(scene.shape_free(box, make_pose({1.4, -0.1, 0.415}))) << "sunk into the table";
  EXPECT_TRUE(scene.shape_free(box, make_pose({1.4, -0.1, 0.415}), {"table"}));
  EXPECT_FALSE(scene.shape_free(box, make_pose({1.62, 0.2, 0.426}))) << "on the other cube";
  EXPECT_TRUE(scene.shape_free(box, make_pose({1.62, 0.2, 0.426}), {"cube"}));
  // The robot's own links count, unless ignored: the outstretched gripper is at x ≈ 0.9.
  const Eigen::Vector3d gripper = sim.link_pose("arm_gripper").translation();
  EXPECT_FALSE(scene.shape_free(box, make_pose(gripper)));
  EXPECT_TRUE(scene.shape_free(box, make_pose(gripper), IgnoreSet().add(BodyCategory::Robot)));
}

TEST(CollisionScene, SweptBasePath_ReturnsTheFirstBlockerAlongIt) {
  SceneSpec s = robot_scene();
  s.robot.arm_start = {{"arm", kFolded}};
  s.furniture = {wall_at_x("wall", 3.0)};
  s.objects = {cube("cube", {1.5, 0.1, 0.025}), cube("beside", {1.5, 1.0, 0.025})};
  MoverSpec m;
  m.name = "cart";
  m.shape = Shape::box(0.3, 0.3, 0.3);
  m.waypoints = {{2.6, 1.35, 0.15}};  // in the way at the end of the second segment
  s.movers = {m};
  Simulation sim(s);
  const CollisionScene& scene = sim.collision_scene();
  const std::vector<Pose2> path{{0, 0, 0}, {2.6, 0, 0}, {2.6, 1.0, pi / 2}};
  const auto first = scene.first_base_path_blocker(path);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->body, "cube");
  EXPECT_EQ(first->category, BodyCategory::Object);
  EXPECT_EQ(first->segment, 0u);
  EXPECT_NEAR(first->pose.x, 1.5 - 0.025 - 0.25, 0.03) << "where the base's front meets it";
  const auto second = scene.first_base_path_blocker(path, {"cube"});
  ASSERT_TRUE(second);
  EXPECT_EQ(second->body, "wall") << "the folded arm (0.45 m ahead) reaches the wall at 2.95";
  // The planner's path_clear: movable bodies only.
  const auto movable =
      scene.first_base_path_blocker(path, IgnoreSet{"cube"}.add(BodyCategory::Furniture));
  ASSERT_TRUE(movable);
  EXPECT_EQ(movable->body, "cart");
  EXPECT_EQ(movable->category, BodyCategory::Mover);
  EXPECT_EQ(movable->segment, 1u);
  const std::vector<Pose2> sideways{{0, 0, 0}, {0, -2.0, 0}};
  EXPECT_FALSE(scene.first_base_path_blocker(sideways));
}

// The planner's path_clear asks about the drive with the arms tucked while an arm may still be
// out; the sweep with given joints must not see the arm where it is now.
TEST(CollisionScene, SweptBasePath_WithGivenJointsIgnoresWhereTheArmIsNow) {
  SceneSpec s = robot_scene();
  s.robot.arm_start = {{"arm", {0.0, 0.0, 0.0, 0.0}}};  // outstretched: the gripper at x ≈ 0.9
  ObjectSpec post = cube("post", {0.9, -1.0, 0.5});
  post.shape = Shape::box(0.1, 0.1, 1.0);
  s.objects = {post};
  Simulation sim(s);
  const CollisionScene& scene = sim.collision_scene();
  const std::vector<Pose2> sideways{{0, 0, 0}, {0, -2.0, 0}};
  const auto now = scene.first_base_path_blocker(sideways);
  ASSERT_TRUE(now);
  EXPECT_EQ(now->body, "post") << "the outstretched arm sweeps through the post";
  EXPECT_FALSE(scene.first_base_path_blocker(sideways, ArmJoints{kFolded}))
      << "the folded arm reaches 0.45 m ahead, short of the post";
}

// The sweep's cheap first pass (is any body near the path at all?) must count what the arm
// holds: here only the held bar, 0.15 m past the end of the outstretched arm, reaches the post.
TEST(CollisionScene, SweptBasePath_AHeldObjectSweepsToo) {
  SceneSpec s = robot_scene();  // the arm starts outstretched: the TCP is at x ≈ 1.02
  ObjectSpec bar = cube("bar", {3.0, 3.0, 0.025});
  bar.shape = Shape::box(0.3, 0.05, 0.05);  // held centred on the TCP, along the arm
  s.objects = {bar};
  s.robot.initially_held = {{"arm", "bar"}};
  const Eigen::Vector3d tcp = Simulation(s).tcp_pose("arm").translation();
  MoverSpec post;  // a mover that stays: it hangs in the air where it is put
  post.name = "post";
  post.shape = Shape::box(0.02, 0.02, 0.02);
  post.waypoints = {tcp + Eigen::Vector3d(0.13, -1.0, 0.0)};  // beside the way, at the bar's end
  s.movers = {post};
  Simulation sim(s);
  const CollisionScene& scene = sim.collision_scene();
  const std::vector<Pose2> sideways{{0, 0, 0}, {0, -2.0, 0}};
  // As path_clear asks: furniture (the floor) left out, so the first pass can rule bodies out.
  const IgnoreSet movable = IgnoreSet().add(BodyCategory::Furniture);
  const auto hit = scene.first_base_path_blocker(sideways, movable);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->body, "post");
  EXPECT_NEAR(hit->pose.y, -1.0, 0.05);
  EXPECT_FALSE(scene.first_base_path_blocker(sideways, IgnoreSet(movable).add("bar")))
      << "without the bar in the hand, the arm ends short of the post";
}

TEST(CollisionScene, AHeldObjectMovesWithTheArmInRobotQueries) {
  SceneSpec s = robot_scene();
  s.robot.arm_start = {{"arm", {0.0, -0.3, 0.6, 0.0}}};
  s.objects = {cube("cube", {3.0, 3.0, 0.025})};
  s.robot.initially_held = {{"arm", "cube"}};
  Simulation sim(s);
  const Eigen::Isometry3d tcp = sim.tcp_pose("arm");
  // A post that only the held cube reaches: just beyond the TCP along the approach axis.
  FurnitureSpec post;
  post.name = "post";
  post.size = {0.02, 0.02, 0.02};
  post.position = tcp * Eigen::Vector3d(0.03, 0, 0);
  s.furniture = {post};
  Simulation with_post(s);
  const CollisionScene& scene = with_post.collision_scene();
  EXPECT_EQ(scene.robot_config_collision(with_post.base_pose(), with_post.joints()), "post");
  EXPECT_TRUE(scene.robot_config_free(with_post.base_pose(), with_post.joints(), {"cube"}))
      << "ignoring the held object takes it out of the hand for the query";
  EXPECT_EQ(scene.attached(0), "cube");
  // Elsewhere, the cube goes with the arm: swung away it is free, driven there it is not.
  ArmJoints swung = with_post.joints();
  swung[0][0] = 1.0;
  EXPECT_TRUE(scene.robot_config_free(with_post.base_pose(), swung));
  const Pose2 back{-0.5, 0.0, 0.0};
  EXPECT_TRUE(scene.base_pose_free(back));

  // Released, the cube is just an object in the world.
  with_post.open_gripper("arm");
  EXPECT_FALSE(with_post.collision_scene().attached(0));
}

// Regression: robot queries used to test the held object's world copy too, where the gripper
// holds it now, so a base pose that brings the gripper or the forearm onto that spot was "in
// collision with the held cube" although the cube moves away with the arm.
TEST(CollisionScene, RobotQueriesDoNotSeeTheHeldObjectWhereItIsNow) {
  SceneSpec s = robot_scene();
  s.robot.arm_start = {{"arm", {0.0, -0.3, 0.6, 0.0}}};
  s.objects = {cube("cube", {3.0, 3.0, 0.025})};
  s.robot.initially_held = {{"arm", "cube"}};
  Simulation sim(s);
  const CollisionScene& scene = sim.collision_scene();
  ASSERT_EQ(scene.attached(0), "cube");
  // The base a little forward along its heading: the links behind the gripper come to where
  // the cube is held now.
  const Pose2 now = sim.base_pose();
  for (const double forward : {0.02, 0.04, 0.06, 0.08, 0.10, 0.12, 0.15, 0.2}) {
    const Pose2 ahead{now.x + forward * std::cos(now.theta), now.y + forward * std::sin(now.theta),
                      now.theta};
    EXPECT_TRUE(scene.base_pose_free(ahead)) << forward << " m ahead";
    EXPECT_TRUE(scene.robot_config_free(ahead, sim.joints())) << forward << " m ahead";
  }
}

TEST(CollisionScene, IsRefreshedFromTheSimulationOnDemand) {
  SceneSpec s = robot_scene();
  s.objects = {cube("cube", {2.0, 0.0, 1.0})};
  Simulation sim(s);
  const Shape probe = Shape::box(0.05, 0.05, 0.05);
  EXPECT_FALSE(sim.collision_scene().shape_free(probe, make_pose({2.0, 0.0, 1.0})));
  sim.advance(1.0);  // the cube fell to the floor (and bounced a little)
  EXPECT_TRUE(sim.collision_scene().shape_free(probe, make_pose({2.0, 0.0, 1.0})));
  EXPECT_LT(sim.object_pose("cube").translation().z(), 0.03);
  EXPECT_FALSE(sim.collision_scene().shape_free(probe, sim.object_pose("cube")));
  // The robot's configuration too.
  const CommandId id = sim.follow_base_path({{-1.0, 0.0, 0.0}});
  testing::run_command(sim, id);
  EXPECT_EQ(sim.collision_scene().robot_base(), (Pose2{-1.0, 0.0, 0.0}));
}

}  // namespace
}  // namespace pabt::world
