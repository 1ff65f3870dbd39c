// The built-in manipulation domain against a real simulation: predicates read the world,
// templates bind continuous parameters (HBF style) or say why they cannot; an arm motion that
// a mover stops waits for it to pass instead of failing the action.

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "bt/tree.hpp"
#include "domain_achievers.hpp"
#include "planner/manipulation/arm_actions.hpp"
#include "planner/manipulation/base_actions.hpp"
#include "planner/manipulation/manipulation_domain.hpp"
#include "planner/manipulation/route_clearance.hpp"
#include "planner/manipulation/world_action.hpp"
#include "world/simulation.hpp"

namespace pabt::planner::manipulation {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

std::string status_name(bt::Status s) {
  return std::string(bt::to_string(s));
}

world::SceneSpec scene() {
  world::SceneSpec s;
  s.base_dir = std::string(PABT_SOURCE_DIR) + "/scenarios";
  s.robot.urdf = "robots/single_arm.urdf";
  s.robot.arm_start = {{"arm", {0.0, -1.2, 2.4, 0.3}}};
  world::ObjectSpec cube;
  cube.name = "cube";
  cube.shape = world::Shape::box(0.05, 0.05, 0.05);
  cube.position = {0.45, 0.4, 0.025};  // within reach of the arm from the start, off the way ahead
  world::ObjectSpec ball;
  ball.name = "ball";
  ball.shape = world::Shape::sphere(0.12);
  ball.position = {-2.0, 2.0, 0.12};
  world::ObjectSpec puck = cube;
  puck.name = "puck";
  puck.position = {-2.0, -2.0, 0.025};
  s.objects = {cube, ball, puck};
  // Someone rolls the ball onto the straight way from the robot to the zone at t = 0.5 s.
  world::EventSpec roll;
  roll.name = "roll";
  roll.kind = world::EventSpec::Kind::TeleportObject;
  roll.at_time = 0.5;
  roll.target = "ball";
  roll.position = {1.2, 0.0, 0.12};
  s.events = {roll};
  s.regions = {{"zone", {2.0, -0.3, 0.0}, {2.6, 0.3, 0.3}},
               {"slot", {2.0, 1.0, 0.0}, {2.02, 1.02, 0.3}}};
  s.charger = world::ChargerSpec{"charger", {-3.0, -3.0}, 0.35};
  return s;
}

struct DomainFixture : ::testing::Test {
  world::SceneSpec spec = scene();
  world::Simulation sim{spec};
  ManipulationContext ctx{sim, DomainParams{}};
  Domain domain = make_manipulation_domain(ctx);
  bool holds(const char* text) { return domain.bind(parse_literal(text))(); }
  std::vector<ActionInstance> achievers(const char* text, std::string* why = nullptr) {
    return testing::achievers_of(domain, text, why);
  }
};

TEST_F(DomainFixture, ActionNamesAreTheTemplatesTheDomainAdds) {
  // The scenario loader checks faults' actions against the names: they must not drift.
  std::vector<std::string> names;
  for (const ActionTemplate& t : domain.templates())
    names.push_back(t.name);
  EXPECT_EQ(names, manipulation_action_names());
}

TEST_F(DomainFixture, PredicatesReadTheWorld) {
  sim.step(24);
  EXPECT_TRUE(holds("hand_empty(arm)"));
  EXPECT_FALSE(holds("holding(arm, cube)"));
  EXPECT_FALSE(holds("in_region(cube, zone)"));
  EXPECT_TRUE(holds("reachable(arm, cube)")) << "the cube lies 0.6 m from the base";
  EXPECT_FALSE(holds("reachable(arm, ball)")) << "the ball is 2.8 m away";
  EXPECT_TRUE(holds("battery_ok"));
  EXPECT_TRUE(holds("arm_ok(arm)"));
  EXPECT_FALSE(holds("absent(cube)"));
  EXPECT_TRUE(holds("not_held(cube)"));
  EXPECT_FALSE(holds("robot_at(charger)"));
  EXPECT_FALSE(holds("path_clear(zone)")) << "no route to the zone has been bound";
  EXPECT_EQ(manipulation_vocabulary().size(), 12u);  // ... room_for, blocks, not_held
  EXPECT_THROW(domain.bind(parse_literal("holding(arm)")), std::invalid_argument);
}

// A reach query outside the arm's workspace ball fails without IK: the robot asks `reachable`
// every tick as it drives up to a cube, and a failing IK query tries every grasp with every
// restart.
TEST_F(DomainFixture, AReachBeyondTheArmsLengthFailsWithoutIk) {
  sim.step(24);
  // The shoulder is 0.15 m ahead of the base's centre, 0.52 m up, and reaches 0.87 m.
  const world::Pose2 at_cube{0.45 - 0.6, 0.4, 0.0};   // the cube 0.6 m ahead: in reach
  const world::Pose2 too_far{0.45 - 0.95, 0.4, 0.0};  // 0.95 m ahead: 0.94 m from the shoulder
  const Eigen::Vector3d cube = sim.object_pose("cube").translation();
  EXPECT_FALSE(ctx.reach().beyond_reach(0, at_cube, cube, 0.0));
  EXPECT_TRUE(ctx.reach().beyond_reach(0, too_far, cube, 0.0));
  EXPECT_FALSE(ctx.reach().beyond_reach(0, too_far, cube, 0.1)) << "the slack widens the ball";

  EXPECT_TRUE(ctx.reach().plan_grasp(0, "cube", at_cube).has_value());
  const std::size_t ik_before = ctx.stats().ik_queries;
  EXPECT_FALSE(ctx.reach().plan_grasp(0, "cube", too_far).has_value());
  EXPECT_FALSE(ctx.reach().plan_release(0, cube, too_far).has_value());
  EXPECT_EQ(ctx.stats().ik_queries, ik_before);
}

TEST_F(DomainFixture, PickHasTopAndSideAlternativesCheapestFirst) {
  const auto alts = achievers("holding(arm, cube)");
  ASSERT_EQ(alts.size(), 2u);
  EXPECT_EQ(alts[0].name, "Pick(arm, cube)");
  EXPECT_EQ(alts[1].name, "PickSide(arm, cube)");
  EXPECT_EQ(alts[0].preconditions.back().to_string(), "reachable(arm, cube)");
  std::string why;
  EXPECT_TRUE(achievers("holding(arm, vase)", &why).empty());
  EXPECT_THAT(why, HasSubstr("'vase' is not in the world"));
}

TEST_F(DomainFixture, PlaceBindsAFreePlacementOrSaysItCannotFit) {
  const auto alts = achievers("in_region(cube, zone)");
  ASSERT_EQ(alts.size(), 1u);
  EXPECT_EQ(alts[0].name, "Place(arm, cube, zone#1)");
  const auto spot = ctx.place_point("zone#1");
  ASSERT_TRUE(spot.has_value());
  EXPECT_GE(spot->x(), 2.0);
  EXPECT_LE(spot->x(), 2.6);
  EXPECT_GE(spot->y(), -0.3);
  EXPECT_LE(spot->y(), 0.3);
  std::string why;
  EXPECT_TRUE(achievers("in_region(cube, slot)", &why).empty());
  EXPECT_THAT(why, HasSubstr("no collision-free placement of 'cube' fits in 'slot'"));
}

TEST_F(DomainFixture, MoveToBindsABasePoseAndARouteThatPathClearChecks) {
  const auto alts = achievers("reachable(arm, puck)");
  ASSERT_EQ(alts.size(), 1u);
  EXPECT_EQ(alts[0].name, "MoveTo(arm, puck)");
  EXPECT_EQ(alts[0].preconditions.front().to_string(), "path_clear(puck)");
  const Route* route = ctx.routes().route("puck");
  ASSERT_NE(route, nullptr);
  EXPECT_GE(route->path.size(), 2u);
  EXPECT_LE(world::planar_distance(route->goal, {-2.0, -2.0, 0.0}), 0.85);
  sim.step(1);
  EXPECT_TRUE(holds("path_clear(puck)"));
  std::string why;
  EXPECT_TRUE(achievers("reachable(arm, ball)", &why).empty()) << "a 24 cm ball cannot be grasped";
  EXPECT_THAT(why, HasSubstr("no free base pose from which 'arm' reaches 'ball'"));
}

// Planning work is counted where planning CPU is timed: the motion queries of a binding, and
// whatever an executive's scope wraps; a condition asked outside every scope is not planning.
TEST_F(DomainFixture, GeometricQueriesCountAsPlanningWorkOnlyInsideAPlanningScope) {
  const MotionStats& stats = ctx.stats();
  sim.step(1);
  ASSERT_TRUE(holds("reachable(arm, cube)"));  // IK and collision checks, outside any scope
  EXPECT_GT(stats.ik_queries, 0u);
  EXPECT_EQ(stats.planning_work.ik_solves, 0u);
  EXPECT_EQ(stats.planning_work.collision_checks, 0u);

  // A binding samples base poses (IK, checks) and plans a route (checks): planning work.
  ASSERT_EQ(achievers("reachable(arm, puck)").size(), 1u);
  const std::size_t checks = stats.planning_work.collision_checks;
  const std::size_t ik = stats.planning_work.ik_solves;
  EXPECT_GT(checks, 0u);
  EXPECT_GT(ik, 0u);

  // The executive's scope around a refinement and the context's own scopes inside it nest:
  // each query counts once.
  const world::Pose2 here = sim.base_pose();
  {
    const PlanningMeter::Scope refinement(ctx.meter());
    EXPECT_TRUE(ctx.checker().robot_free(here, sim.joints(), {}));
    EXPECT_EQ(stats.planning_work.collision_checks, checks + 1);
    {
      const PlanningMeter::Scope motion_query(ctx.meter());
      EXPECT_TRUE(ctx.checker().robot_free(here, sim.joints(), {}));
    }
    EXPECT_EQ(stats.planning_work.collision_checks, checks + 2);
    EXPECT_TRUE(
        ctx.checker().robot_free(here, sim.joints(), {}));  // the inner scope closed, not this one
    EXPECT_EQ(stats.planning_work.collision_checks, checks + 3);
  }
  EXPECT_TRUE(ctx.checker().robot_free(here, sim.joints(), {}));  // every scope has closed
  EXPECT_EQ(stats.planning_work.collision_checks, checks + 3);
  EXPECT_EQ(stats.planning_work.ik_solves, ik);
}

// A route may touch the place's own object where it starts and ends, never on the way: one
// that drove through the cube on the way to its far side would push the cube off before the
// arm got to it.
TEST(RouteToAPlace, GoesAroundThePlacesObjectOnTheWay) {
  world::SceneSpec spec = scene();
  spec.objects[0].position = {1.0, 0.0, 0.025};  // the cube, on the straight way ahead
  spec.events.clear();
  world::Simulation sim{spec};
  ManipulationContext ctx{sim, DomainParams{}};
  sim.step(1);
  const world::Pose2 far_side{2.0, 0.0, 0.0};
  const auto route = ctx.routes().plan_route(far_side, world::IgnoreSet{"cube"});
  ASSERT_TRUE(route.has_value());
  world::IgnoreSet movers;
  movers.add(world::BodyCategory::Mover);
  const auto blocker = sim.collision_scene().first_base_path_blocker(route->path, movers);
  EXPECT_FALSE(blocker.has_value()) << "the route runs into '" << blocker->body << "'";
}

// A tall object lists its side grasps first. When none of them works (the single arm cannot
// come in level at floor height), the top-down ones must still be tried: `reachable` asks for
// any grasp, and an upright can that only a top-down grasp takes must not be out of reach.
TEST(GraspFamilies, AnyGraspFindsTheTopDownGraspOfATallCylinderWhenNoSideGraspWorks) {
  world::SceneSpec spec = scene();
  world::ObjectSpec can;
  can.name = "can";
  can.shape = world::Shape::cylinder(0.025, 0.08);
  can.position = {0.55, 0.0, 0.04};
  spec.objects = {can};
  spec.events.clear();
  world::Simulation sim{spec};
  ManipulationContext ctx{sim, DomainParams{}};
  sim.step(24);
  const world::Pose2 base = sim.base_pose();
  ASSERT_FALSE(ctx.reach().plan_grasp(0, "can", base, GraspFamily::Side).has_value())
      << "the premise: no side grasp of the can from here";
  ASSERT_TRUE(ctx.reach().plan_grasp(0, "can", base, GraspFamily::TopDown).has_value());
  EXPECT_TRUE(ctx.reach().plan_grasp(0, "can", base, GraspFamily::Any).has_value());
  EXPECT_TRUE(ctx.reach().reachable("arm", "can"));
}

// A grasp plan's target configuration is one the Pick's move to it accepts: touching the object
// and the floor, never the table the object stands on. A side grasp of a small cube deep on a
// table brings the forearm down to the table top; the grasp check once let the table be touched
// (as a release may touch it), the move then refused its goal every time, and the Pick failed
// on every retry from wherever it was planned.
TEST(GraspOnATable, TheTargetConfigurationIsFreeForTheMoveToIt) {
  world::SceneSpec spec = scene();
  spec.events.clear();
  world::FurnitureSpec table;
  table.name = "table";
  table.size = {0.8, 1.2, 0.45};
  table.position = {1.2, 0.0, 0.225};
  spec.furniture = {table};
  world::ObjectSpec cube;
  cube.name = "cube";
  cube.shape = world::Shape::box(0.04, 0.04, 0.04);
  cube.position = {1.0, 0.0, 0.47};  // 0.2 m in from the table's near edge
  spec.objects = {cube};
  world::Simulation sim{spec};
  ManipulationContext ctx{sim, DomainParams{}};
  sim.step(24);
  int grasps = 0;
  for (double x = 0.05; x <= 0.45; x += 0.05) {
    for (double yaw : {-0.3, 0.0, 0.3}) {
      const world::Pose2 base{x, 0.0, yaw};
      for (const GraspFamily family : {GraspFamily::Side, GraspFamily::TopDown}) {
        const auto plan = ctx.reach().plan_grasp(0, "cube", base, family);
        if (!plan) continue;
        ++grasps;
        world::ArmJoints q = sim.joints();
        q[0] = plan->q_target;
        const auto hit = sim.collision_scene().arm_config_collision(
            0, base, q, world::IgnoreSet{"cube", world::kFloorName});
        EXPECT_FALSE(hit.has_value())
            << "from x " << x << ", yaw " << yaw << ": the grasp touches '" << *hit << "'";
      }
    }
  }
  EXPECT_GT(grasps, 0) << "the premise: the cube is reached from some of these poses";
}

// scene() with only a bottle (a 20 cm cylinder, 5 cm across) standing on the floor, and no
// events: top-down and side grasps both reach it from some base poses, one of them from others.
world::SceneSpec bottle_scene() {
  world::SceneSpec spec = scene();
  world::ObjectSpec bottle;
  bottle.name = "bottle";
  bottle.shape = world::Shape::cylinder(0.025, 0.2);
  bottle.position = {-1.0, 0.3, 0.1};
  spec.objects = {bottle};
  spec.events.clear();
  return spec;
}

// Holding an object is a fallback over its grasp families. MoveTo's base pose is one from which
// both reach when there is one, so that when the first grasp fails the second can still be
// tried from where the robot stands.
TEST(GraspFamilies, TheBasePoseForAnObjectIsOneFromWhichBothFamiliesReach) {
  world::SceneSpec spec = bottle_scene();
  spec.robot.start = {-2.0, 0.0, 0.0};
  world::Simulation sim{spec};
  ManipulationContext ctx{sim, DomainParams{}};
  sim.step(24);
  const BaseGoals goals = ctx.binder().sample_base_poses(0, "bottle", 1);
  ASSERT_EQ(goals.poses.size(), 1u);
  EXPECT_TRUE(goals.every_grasp_family);
  const auto& poses = goals.poses;
  EXPECT_TRUE(ctx.reach().plan_grasp(0, "bottle", poses[0], GraspFamily::TopDown).has_value());
  EXPECT_TRUE(ctx.reach().plan_grasp(0, "bottle", poses[0], GraspFamily::Side).has_value());
}

// On the way to a base pose chosen so that both grasp families reach, `reachable` asks for
// both: a drive that stopped at the first pose where only one reaches would leave the fallback
// from a failed grasp to the other family nothing to fall back on. Without such a route, and at
// its goal, one family is enough.
TEST(GraspFamilies, OnTheWayToAPoseForBothFamiliesOneFamilyIsNotEnough) {
  world::SceneSpec spec = bottle_scene();

  // A start from which the top-down grasp reaches the bottle and the side grasp does not.
  std::optional<world::Pose2> top_only;
  {
    spec.robot.start = {-2.0, 0.0, 0.0};
    world::Simulation sim{spec};
    ManipulationContext ctx{sim, DomainParams{}};
    for (double r = 0.40; r <= 0.80 && !top_only; r += 0.05) {
      for (double a = -M_PI; a < M_PI && !top_only; a += M_PI / 12) {
        const world::Pose2 p{-1.0 + r * std::cos(a), 0.3 + r * std::sin(a),
                             world::wrap_angle(a + M_PI)};
        if (ctx.reach().plan_grasp(0, "bottle", p, GraspFamily::TopDown) &&
            !ctx.reach().plan_grasp(0, "bottle", p, GraspFamily::Side)) {
          top_only = p;
        }
      }
    }
  }
  ASSERT_TRUE(top_only.has_value()) << "the premise: a pose from which only the top grasp reaches";

  spec.robot.start = *top_only;
  world::Simulation sim{spec};
  ManipulationContext ctx{sim, DomainParams{}};
  sim.step(24);
  EXPECT_TRUE(ctx.reach().reachable("arm", "bottle")) << "no route bound: one family is enough";
  ASSERT_TRUE(ctx.binder().bind_route(0, "bottle"));
  const Route* route = ctx.routes().route("bottle");
  ASSERT_NE(route, nullptr);
  ASSERT_EQ(route->every_grasp_family_arm, std::optional<std::size_t>{0});
  ASSERT_GT(world::planar_distance(route->goal, sim.base_pose()), Route::kAtGoal);
  EXPECT_FALSE(ctx.reach().reachable("arm", "bottle"))
      << "on the way to the goal for both families";

  const world::CommandId drive = sim.follow_base_path(route->path);
  while (sim.command_status(drive).running())
    sim.step();
  ASSERT_TRUE(sim.command_status(drive).succeeded());
  EXPECT_LE(world::planar_distance(route->goal, sim.base_pose()), Route::kAtGoal);
  EXPECT_TRUE(ctx.reach().reachable("arm", "bottle")) << "at the goal";
}

// The dual-arm robot's arms sit off the base's centre line. An object held tilted (a cube that
// fell and was picked up lying on an edge) is put down upright along a tilted approach, which a
// yaw-then-pitch arm can only make in the vertical plane through its own shoulder.
TEST(PlaceApproach, TheOffsetArmPutsDownACubeItHoldsTilted) {
  const Eigen::Vector3d cube_centre{0.55, -0.35, 0.025};
  world::SceneSpec spec;
  spec.base_dir = std::string(PABT_SOURCE_DIR) + "/scenarios";
  spec.robot.urdf = "robots/dual_arm.urdf";
  const std::vector<double> travel{0.0, -1.2, 2.4, 0.3};
  spec.robot.arm_start = {{"left", travel}, {"right", travel}};
  // The region's floor is at the cube's half height: a release there puts the cube's centre on
  // it (a region's place point is the centre of its floor).
  spec.regions = {{"spot", {1.4, 0.9, 0.025}, {1.6, 1.1, 0.3}}};
  world::ObjectSpec cube;
  cube.name = "cube";
  cube.shape = world::Shape::box(0.05, 0.05, 0.05);
  cube.position = {-2.0, -2.0, 0.025};
  spec.objects = {cube};
  world::EventSpec bring;  // the cube appears where the arm waits, once the arm is there
  bring.name = "bring";
  bring.kind = world::EventSpec::Kind::TeleportObject;
  bring.at_time = 4.0;
  bring.target = "cube";
  bring.position = cube_centre;
  spec.events = {bring};
  world::Simulation sim{spec};
  ManipulationContext ctx{sim, DomainParams{}};
  const auto run = [&](world::CommandId id) {
    while (sim.command_status(id).running())
      sim.step();
    return sim.command_status(id).succeeded();
  };

  // The right arm down at the cube's spot with its approach 45 degrees off vertical.
  const Eigen::Vector3d shoulder =
      sim.robot().fk("right", travel, sim.base_pose()).link_poses.front().translation();
  const Eigen::Vector2d out = (cube_centre - shoulder).head<2>().normalized();
  const auto tilted =
      ctx.reach().solve_ik(1, sim.base_pose(), cube_centre,
                           Eigen::Vector3d(out.x(), out.y(), -1.0).normalized(), travel);
  ASSERT_TRUE(tilted.has_value());
  ASSERT_TRUE(run(sim.follow_arm_path("right", {travel, *tilted})));
  while (sim.time() < 4.1)
    sim.step();
  ASSERT_TRUE(run(sim.close_gripper("right")));
  ASSERT_EQ(sim.held_object("right"), "cube");

  EXPECT_FALSE(ctx.binder().sample_base_poses(1, "spot", 1).poses.empty())
      << "no base pose lets the right arm put the tilted cube down at the spot";
}

TEST_F(DomainFixture, ABallRolledOntoTheRouteBlocksItAndCanBePushedOrCarriedAside) {
  ASSERT_FALSE(achievers("in_region(cube, zone)").empty());
  std::string why;
  ASSERT_FALSE(achievers("reachable(arm, zone#1)", &why).empty()) << why;
  const Route* route = ctx.routes().route("zone#1");
  ASSERT_NE(route, nullptr);
  sim.step(1);
  EXPECT_TRUE(holds("path_clear(zone#1)"));
  sim.advance(1.0);  // the ball is rolled onto the way
  EXPECT_FALSE(holds("path_clear(zone#1)"));
  const auto blocker = ctx.routes().route_blocker("zone#1");
  ASSERT_TRUE(blocker.has_value());
  EXPECT_EQ(blocker->body, "ball");
  const auto clear = achievers("path_clear(zone#1)");
  ASSERT_EQ(clear.size(), 2u);
  EXPECT_EQ(clear[0].name, "PushAside(ball, zone#1)");
  EXPECT_EQ(clear[0].preconditions.front().to_string(), "robot_at(push(ball))");
  EXPECT_EQ(clear[1].name, "MoveAside(arm, ball, zone#1)");
  const auto start = ctx.place_point("push(ball)");
  ASSERT_TRUE(start.has_value());
  EXPECT_NEAR((start->head<2>() - Eigen::Vector2d(1.2, 0.0)).norm(), 0.57, 0.05)
      << "the push starts beside the ball, across the route";
}

// Two objects on one route: clearing the first does not clear the way. path_clear gets one
// MoveAside per object on the route, in the order the drive meets them, each guarded by
// `blocks(object, place)`, so that the way bound to an object that was moved gives over to
// the next instead of carrying the same object about again (tests/scenarios/robust/
// two_blockers.yaml).
TEST(MoveAside, EveryObjectOnTheRouteGetsAWayGuardedByBlocks) {
  world::SceneSpec spec = scene();
  world::EventSpec puck_on_route;
  puck_on_route.name = "puck_on_route";
  puck_on_route.kind = world::EventSpec::Kind::TeleportObject;
  puck_on_route.at_time = 0.5;
  puck_on_route.target = "puck";
  puck_on_route.position = {0.8, 0.0, 0.025};
  world::EventSpec puck_away = puck_on_route;
  puck_away.name = "puck_away";
  puck_away.at_time = 1.5;
  puck_away.position = {-2.0, -2.0, 0.025};
  spec.events.push_back(puck_on_route);
  spec.events.push_back(puck_away);
  world::Simulation sim{spec};
  ManipulationContext ctx{sim, DomainParams{}};
  const Domain domain = make_manipulation_domain(ctx);
  const auto holds = [&](const char* text) { return domain.bind(parse_literal(text))(); };
  const Instances placed = domain.achievers(parse_literal("in_region(cube, zone)"));
  ASSERT_FALSE(placed.empty()) << placed.why_not;
  const Instances reached = domain.achievers(parse_literal("reachable(arm, zone#1)"));
  ASSERT_FALSE(reached.empty()) << reached.why_not;
  sim.advance(1.0);  // the puck is put and the ball rolled onto the way
  ASSERT_FALSE(holds("path_clear(zone#1)"));

  const auto blockers = ctx.routes().route_blockers("zone#1", 8);
  ASSERT_EQ(blockers.size(), 2u);
  EXPECT_EQ(blockers[0].body, "puck") << "the drive meets the puck first";
  EXPECT_EQ(blockers[1].body, "ball");
  const std::vector<ActionInstance> clear =
      domain.achievers(parse_literal("path_clear(zone#1)")).found;
  std::vector<std::string> names;
  for (const ActionInstance& i : clear)
    names.push_back(i.name);
  EXPECT_THAT(names, ::testing::ElementsAre("MoveAside(arm, puck, zone#1)",
                                            "MoveAside(arm, ball, zone#1)"));
  ASSERT_FALSE(clear.empty());
  EXPECT_EQ(clear[0].preconditions.front().to_string(), "blocks(puck, zone#1)");
  EXPECT_TRUE(holds("blocks(puck, zone#1)"));
  EXPECT_TRUE(holds("blocks(ball, zone#1)"));
  EXPECT_FALSE(holds("blocks(cube, zone#1)")) << "the cube lies beside the way";

  sim.advance(1.0);  // someone takes the puck away
  EXPECT_FALSE(holds("blocks(puck, zone#1)")) << "its way no longer applies";
  EXPECT_TRUE(holds("blocks(ball, zone#1)"));
  EXPECT_FALSE(holds("path_clear(zone#1)"));
}

// A spot for an object carried aside keeps the robot's footprint, the object's reach and the
// distance from which a route is resumed from the route's centre line: from every pose the
// robot resumes the route from, the drive sweeps past it.
TEST(RouteClearance, CoversTheFootprintTheObjectAndTheResumeDistance) {
  world::Simulation sim{scene()};
  ManipulationContext ctx{sim, DomainParams{}};
  const double footprint = footprint_radius(sim.robot(), ctx.checker().travel_configuration());
  // The base is a 0.5 m square: half its diagonal, 0.354 m, at least; the tucked arm stays
  // over it.
  EXPECT_GE(footprint, 0.353);
  EXPECT_LT(footprint, 0.6);
  const world::Shape cube = world::Shape::box(0.06, 0.06, 0.06);
  EXPECT_NEAR(object_reach(cube), 0.052, 1e-3);
  EXPECT_NEAR(route_clearance(footprint, cube, 0.25), footprint + 0.052 + 0.25, 1e-3);
  EXPECT_GT(route_clearance(footprint, cube, DomainParams{}.route_reuse_distance),
            DomainParams{}.put_down_clearance)
      << "the old fixed clearance left spots that the drive sweeps from a pose near the route";
}

// Waiting clears a route only of a mover. When an object stands on it, WaitUntilClear fails at
// once instead of waiting out its timeout, so that the subtree's other ways to clear the route
// (or a refresh of its achievers) take over without the robot standing still for 30 s.
TEST_F(DomainFixture, WaitUntilClearFailsAtOnceWhenAnObjectBlocksTheRoute) {
  ASSERT_FALSE(achievers("in_region(cube, zone)").empty());
  ASSERT_FALSE(achievers("reachable(arm, zone#1)").empty());
  sim.advance(1.0);  // the ball is rolled onto the way
  ASSERT_EQ(ctx.routes().route_blocker("zone#1").value_or(world::PathBlocker{}).body, "ball");
  bt::Tree tree{[this] { return sim.time(); }};
  tree.set_root(
      tree.adopt(std::make_unique<WaitAction>(ctx, std::make_shared<WaitLedger>(30.0), "zone#1"),
                 "WaitUntilClear(zone#1)"));
  tree.tick();  // starts it (starts are applied after the tick's halts)
  EXPECT_EQ(status_name(tree.tick()), "FAILURE") << "within the same instant, without waiting";
}

TEST_F(DomainFixture, RechargeNeedsTheCharger) {
  const auto alts = achievers("battery_ok");
  ASSERT_EQ(alts.size(), 1u);
  EXPECT_EQ(alts[0].preconditions.front().to_string(), "robot_at(charger)");
}

// scene() with only the cube, held by the arm in its travel pose, and no events.
world::SceneSpec holding_the_cube() {
  world::SceneSpec spec = scene();
  spec.objects.resize(1);  // the cube
  spec.events.clear();
  spec.robot.initially_held = std::make_pair(std::string("arm"), std::string("cube"));
  return spec;
}

// An arm motion stopped short (by a wall) can leave the arm raised with the gripper pointing
// up, holding the cube it took from above upside down relative to how it rested. Putting down
// the cube's axis that is most nearly up now would need the gripper to come from below, which
// no arm can; the release comes from above instead (blocking_cube seed 31 ended unachievable,
// every put-down spot "out of reach").
TEST(PlaceApproach, ACubeHeldWithTheGripperPointingUpIsPutDownFromAbove) {
  // Held as from above: in the travel pose the gripper points (almost) straight down.
  const world::SceneSpec spec = holding_the_cube();
  world::Simulation sim{spec};
  ManipulationContext ctx{sim, DomainParams{}};
  const std::vector<double> raised{-0.28, -0.52, -0.91, 0.69};  // where seed 31's arm stopped
  const world::CommandId raise = sim.follow_arm_path("arm", {raised}, 1.0);
  while (sim.command_status(raise).running())
    sim.step();
  ASSERT_TRUE(sim.command_status(raise).succeeded());
  ASSERT_EQ(sim.held_object("arm"), "cube");
  const auto approach_up = [&](std::span<const double> q) {
    return sim.robot().tcp_pose(0, q, sim.base_pose()).linear().col(0).z();  // TCP x: approach
  };
  ASSERT_GT(approach_up(sim.joint_positions("arm")), 0.5) << "the gripper points up";

  const auto plan = ctx.reach().plan_release(0, {0.6, 0.3, 0.027}, sim.base_pose());
  ASSERT_TRUE(plan.has_value()) << "no release of the cube in front of the robot";
  EXPECT_LT(approach_up(plan->q_target), -0.95) << "the release comes from above";
}

// ---- an arm motion stopped by a mover waits for it ------------------------------------------

// The robot of scene() with its arm stretched out ahead, nothing else around but `cart`: a box
// of the size of a low table under the arm, which stands there until `leaves_at` and then
// drives off sideways at 1 m/s (never, when `leaves_at` is empty). `as_furniture` puts a
// table there instead.
world::SceneSpec cart_scene(std::optional<double> leaves_at, bool as_furniture = false) {
  world::SceneSpec s = scene();
  s.robot.arm_start = {{"arm", {0.0, 0.0, 0.0, 0.0}}};
  s.objects.clear();
  s.events.clear();
  s.regions.clear();
  if (as_furniture) {
    world::FurnitureSpec table;
    table.name = "table";
    table.size = {0.6, 0.8, 0.3};
    table.position = {0.9, 0.0, 0.15};
    s.furniture = {table};
    return s;
  }
  world::MoverSpec cart;
  cart.name = "cart";
  cart.shape = world::Shape::box(0.6, 0.8, 0.3);
  cart.waypoints = {{0.9, 0.0, 0.15}};
  if (leaves_at) {
    cart.waypoints.push_back({0.9, 3.0, 0.15});
    cart.speed = 1.0;
    cart.start_time = *leaves_at;
  }
  s.movers = {cart};
  return s;
}

// The arm pitched down onto where the cart stands (its straight joint-space line runs into the
// cart's top): the blocked motion, issued as a one-step WorldAction.
const std::vector<double> kArmDown{0.0, 0.6, 0.0, 0.0};

class ArmDown final : public WorldAction {
 public:
  explicit ArmDown(ManipulationContext& ctx) : WorldAction(ctx) {}
  std::vector<double> issued_at;  ///< simulated time of every run of the step

 private:
  std::vector<Step> script() override {
    return {[this] {
      issued_at.push_back(ctx_.sim().time());
      return StepResult::issued(ctx_.sim().follow_arm_path("arm", {kArmDown}, 1.0));
    }};
  }
};

// Ticks `action` like the executive does (tick, then advance the world by `dt`) until it
// returns SUCCESS or FAILURE or `max_seconds` pass. Records each tick's time and status.
struct ActionRun {
  std::vector<std::pair<double, bt::Status>> ticks;
  bt::Status last = bt::Status::Idle;
  double ended_at = -1.0;
  bool running_throughout(double from, double to) const {
    for (const auto& [t, st] : ticks) {
      if (t >= from && t < to && st != bt::Status::Running) return false;
    }
    return true;
  }
};

ActionRun tick_until_done(bt::Tree& tree, world::Simulation& sim, double max_seconds,
                          double dt = 0.05) {
  ActionRun run;
  while (sim.time() < max_seconds) {
    run.last = tree.tick();
    run.ticks.emplace_back(sim.time(), run.last);
    if (run.last == bt::Status::Success || run.last == bt::Status::Failure) {
      run.ended_at = sim.time();
      break;
    }
    sim.advance(dt);
  }
  return run;
}

// Four routes crossing where the robot stands (the origin): every spot within reach of it lies
// near one of them.
void cross_routes_at_the_origin(ManipulationContext& ctx) {
  for (const double heading : {0.0, M_PI / 4, M_PI / 2, 3 * M_PI / 4}) {
    const world::Pose2 a{-3 * std::cos(heading), -3 * std::sin(heading), heading};
    const world::Pose2 b{3 * std::cos(heading), 3 * std::sin(heading), heading};
    ctx.routes().set_route("way" + std::to_string(heading), Route{b, {a, b}});
  }
}

// PutDown keeps its spot clear of the robot's routes. Where every spot within reach lies near
// one (four routes cross where the robot stands), it drives a short way first and puts the
// object down from there, instead of failing until its retries run out.
TEST(PutDown, DrivesAShortWayWhenNoFreeSpotIsWithinReach) {
  const world::SceneSpec spec = holding_the_cube();
  world::Simulation sim{spec};
  ManipulationContext ctx{sim, DomainParams{}};
  cross_routes_at_the_origin(ctx);
  sim.step(24);
  ASSERT_EQ(sim.held_object("arm"), "cube");
  bt::Tree tree{[&sim] { return sim.time(); }};
  auto& put_down = tree.adopt(std::make_unique<PutDownAction>(ctx, 0, "cube"), "PutDown");
  tree.set_root(put_down);
  const ActionRun run = tick_until_done(tree, sim, 60.0);
  ASSERT_EQ(status_name(run.last), "SUCCESS") << put_down.failure_reason();
  EXPECT_FALSE(sim.held_object("arm").has_value());
  EXPECT_GE(world::planar_distance(sim.base_pose(), {0.0, 0.0, 0.0}), 0.5) << "it drove first";
  const Eigen::Vector3d cube = sim.object_pose("cube").translation();
  EXPECT_GE(ctx.routes().distance_to_routes(cube.head<2>()),
            DomainParams{}.put_down_clearance - 0.05);
}

// Where the bound routes keep every spot within reach of the near ring (0.5-1.5 m) clear, the
// search goes on to the farther ring (1.5-4 m) instead of giving the object up: nothing else in
// the tree can put it down (conflicts seed 19, run seed 3: a blocker carried to a corner of the
// floor between three routes, then "no free spot" until the run ended unachievable).
TEST(PutDown, DrivesFartherWhenTheNearRingHasNoFreeSpot) {
  const world::SceneSpec spec = holding_the_cube();
  world::Simulation sim{spec};
  ManipulationContext ctx{sim, DomainParams{}};
  // Routes every 0.8 m over the square of half side 2.4 m: every spot within 2.4 m + the
  // clearance of the robot is near one, and the arm reaches 0.85 m from a base 1.5 m away.
  for (int k = -3; k <= 3; ++k) {
    const double c = 0.8 * k;
    ctx.routes().set_route("x" + std::to_string(k),
                           Route{{2.4, c, 0}, {{-2.4, c, 0}, {2.4, c, 0}}});
    ctx.routes().set_route("y" + std::to_string(k),
                           Route{{c, 2.4, M_PI / 2}, {{c, -2.4, M_PI / 2}, {c, 2.4, M_PI / 2}}});
  }
  sim.step(24);
  ASSERT_EQ(sim.held_object("arm"), "cube");
  bt::Tree tree{[&sim] { return sim.time(); }};
  auto& put_down = tree.adopt(std::make_unique<PutDownAction>(ctx, 0, "cube"), "PutDown");
  tree.set_root(put_down);
  const ActionRun run = tick_until_done(tree, sim, 90.0);
  ASSERT_EQ(status_name(run.last), "SUCCESS") << put_down.failure_reason();
  EXPECT_FALSE(sim.held_object("arm").has_value());
  EXPECT_GT(world::planar_distance(sim.base_pose(), {0.0, 0.0, 0.0}), 1.5) << "the far ring";
  const Eigen::Vector3d cube = sim.object_pose("cube").translation();
  EXPECT_GE(ctx.routes().distance_to_routes(cube.head<2>()),
            DomainParams{}.put_down_clearance - 0.05);
}

// A search for a spot to put down tries hundreds of spots, a short drive away too. Where two
// searches from one pose found none, PutDown fails at once there: the tree retries it every
// tick while it has attempts left, and the same search from the same spot (it draws new
// samples, but the world has not changed) found nothing twice already.
TEST(PutDown, FailsAtOnceWhereTwoSearchesFoundNoSpot) {
  const world::SceneSpec spec = holding_the_cube();
  world::Simulation sim{spec};
  ManipulationContext ctx{sim, DomainParams{}};
  // Routes every 0.8 m both ways: every spot of the floor lies within 0.4 m of one.
  for (int k = -5; k <= 5; ++k) {
    const double c = 0.8 * k;
    ctx.routes().set_route("x" + std::to_string(k), Route{{4, c, 0}, {{-4, c, 0}, {4, c, 0}}});
    ctx.routes().set_route("y" + std::to_string(k),
                           Route{{c, 4, M_PI / 2}, {{c, -4, M_PI / 2}, {c, 4, M_PI / 2}}});
  }
  sim.step(24);
  bt::Tree tree{[&sim] { return sim.time(); }};
  auto& put_down = tree.adopt(std::make_unique<PutDownAction>(ctx, 0, "cube"), "PutDown");
  tree.set_root(put_down);
  std::vector<std::string> reasons;
  std::vector<bool> searched;  // whether the attempt drew samples
  for (int attempt = 0; attempt < 3; ++attempt) {
    const std::mt19937_64 rng_before = ctx.rng();
    const ActionRun run = tick_until_done(tree, sim, sim.time() + 10.0);
    ASSERT_EQ(status_name(run.last), "FAILURE") << "attempt " << attempt;
    reasons.push_back(put_down.failure_reason());
    searched.push_back(ctx.rng() != rng_before);
  }
  EXPECT_THAT(reasons[0], HasSubstr("no free spot to put 'cube' down"));
  EXPECT_THAT(reasons[1], Not(HasSubstr("searched before")));
  EXPECT_THAT(reasons[2], HasSubstr("searched before"));
  EXPECT_EQ(searched, (std::vector<bool>{true, true, false}));
  EXPECT_EQ(sim.held_object("arm"), "cube");
}

// The short drive's route is planned with every arm tucked, so the dual-arm robot tucks the
// arm that is still out (left there by an action halted mid-reach) too, not only the one that
// holds the object.
TEST(PutDown, TucksEveryArmBeforeItsShortDrive) {
  world::SceneSpec spec;
  spec.base_dir = std::string(PABT_SOURCE_DIR) + "/scenarios";
  spec.robot.urdf = "robots/dual_arm.urdf";
  const std::vector<double> travel{0.0, -1.2, 2.4, 0.3};
  const std::vector<double> reaching_out{0.4, -0.4, 0.9, 0.2};
  spec.robot.arm_start = {{"left", travel}, {"right", travel}};
  world::ObjectSpec cube;
  cube.name = "cube";
  cube.shape = world::Shape::box(0.05, 0.05, 0.05);
  cube.position = {-2.0, -2.0, 0.025};
  spec.objects = {cube};
  spec.robot.initially_held = std::make_pair(std::string("right"), std::string("cube"));
  world::Simulation sim{spec};
  ManipulationContext ctx{sim, DomainParams{}};
  cross_routes_at_the_origin(ctx);
  // The left arm reaches out (travel is how the arms start).
  const world::CommandId reach = sim.follow_arm_path("left", {reaching_out}, 1.0);
  while (sim.command_status(reach).running())
    sim.step();
  ASSERT_TRUE(sim.command_status(reach).succeeded());
  ASSERT_EQ(sim.held_object("right"), "cube");
  bt::Tree tree{[&sim] { return sim.time(); }};
  auto& put_down = tree.adopt(std::make_unique<PutDownAction>(ctx, 1, "cube"), "PutDown");
  tree.set_root(put_down);
  // Where the left arm is when the base starts to move.
  std::optional<std::vector<double>> left_when_driving;
  bt::Status last = bt::Status::Idle;
  while (sim.time() < 60.0 && last != bt::Status::Success && last != bt::Status::Failure) {
    last = tree.tick();
    sim.advance(0.05);
    if (!left_when_driving && world::planar_distance(sim.base_pose(), {0.0, 0.0, 0.0}) > 0.02)
      left_when_driving = sim.joint_positions("left");
  }
  ASSERT_EQ(status_name(last), "SUCCESS") << put_down.failure_reason();
  EXPECT_GE(world::planar_distance(sim.base_pose(), {0.0, 0.0, 0.0}), 0.5) << "it drove first";
  ASSERT_TRUE(left_when_driving.has_value());
  for (std::size_t i = 0; i < travel.size(); ++i)
    EXPECT_NEAR((*left_when_driving)[i], ctx.checker().travel_configuration()[0][i], 1e-3)
        << "left joint " << i;
}

// A broken arm stops wherever it is, and may stop across the space where the other arm tucks
// for a drive: in arm_failure seed 17 (the baseline) the left arm broke reaching across the
// robot's front, and the right arm, holding the cube, could never tuck again ("the arm's goal
// configuration touches 'robot/left_upper_arm'"), nor could any route be planned for a robot
// that touched itself. The right arm now travels turned away from the broken arm on its
// shoulder, by as little as clears it, and the drive goes ahead.
TEST(BrokenArm, TheOtherArmTravelsTurnedAwayFromItWhenItStoppedWhereThatArmTucks) {
  world::SceneSpec spec = scene();
  spec.robot.urdf = "robots/dual_arm.urdf";
  const std::vector<double> travel{0.0, -1.2, 2.4, 0.3};
  spec.robot.arm_start = {{"left", travel}, {"right", travel}};
  spec.objects.erase(spec.objects.begin() + 1, spec.objects.end());  // the cube alone
  spec.objects[0].position = {-2.0, -2.0, 0.025};
  spec.robot.initially_held = std::make_pair(std::string("right"), std::string("cube"));
  spec.events.clear();
  world::FaultSpec breaks;
  breaks.name = "left_breaks";
  breaks.kind = world::FaultSpec::Kind::ArmBreaks;
  breaks.arm = "left";
  breaks.at_time = 4.0;
  spec.faults = {breaks};
  world::Simulation sim{spec};
  ManipulationContext ctx{sim, DomainParams{}};
  const auto move_arm = [&sim](const char* arm, std::vector<double> to) {
    const world::CommandId id = sim.follow_arm_path(arm, {std::move(to)}, 1.0);
    while (sim.command_status(id).running())
      sim.step();
    return sim.command_status(id).succeeded();
  };
  // The right arm, with the cube, out to the side; the left arm reaching across the front, to
  // where it broke in seed 17; then it breaks.
  ASSERT_TRUE(move_arm("right", {-1.2, -1.2, 2.4, 0.3}));
  const std::vector<double> across{-0.815, 0.136, 0.171, 0.615};
  ASSERT_TRUE(move_arm("left", across));
  sim.advance(4.1 - sim.time());
  ASSERT_TRUE(sim.arm_broken("left"));
  ASSERT_EQ(sim.held_object("right"), "cube");
  world::ArmJoints tucked = sim.joints();
  tucked[1] = travel;
  ASSERT_TRUE(sim.collision_scene().self_collision(tucked).has_value())
      << "the cube in the right hand, tucked, would touch the broken left arm";

  const world::ArmJoints q = ctx.checker().travel_configuration();
  EXPECT_EQ(q[0], sim.joint_positions("left")) << "the broken arm where it stopped";
  EXPECT_LT(q[1][0], travel[0]) << "the right arm turned outward, away from the left arm";
  for (std::size_t j = 1; j < travel.size(); ++j)
    EXPECT_EQ(q[1][j], travel[j]) << "only the shoulder turns: joint " << j;
  EXPECT_FALSE(sim.collision_scene().self_collision(q).has_value());
  world::ArmJoints less = q;
  less[1][0] += 0.1;
  EXPECT_TRUE(sim.collision_scene().self_collision(less).has_value()) << "by as little as clears";

  std::string why;
  ASSERT_TRUE(ctx.binder().bind_route(1, "zone", &why)) << why;
  bt::Tree tree{[&sim] { return sim.time(); }};
  auto& move = tree.adopt(std::make_unique<MoveToAction>(ctx, 1, "zone"), "MoveTo(right, zone)");
  tree.set_root(move);
  const ActionRun run = tick_until_done(tree, sim, sim.time() + 60.0);
  ASSERT_EQ(status_name(run.last), "SUCCESS") << move.failure_reason();
  EXPECT_EQ(sim.held_object("right"), "cube");
  for (std::size_t j = 0; j < travel.size(); ++j)
    EXPECT_NEAR(sim.joint_positions("right")[j], q[1][j], 1e-3) << "tucked to it: joint " << j;
}

// A route is resumed from where the robot stands: the stretch that joins the base's pose to
// the route was never planned. Here the robot stands beside a doorway (blocking_cube's walls),
// within reach of the route that it was planned from the start to the goal zone, but turned
// away from the doorway: driving the straight join to the next waypoint sweeps the doorway's
// wall (blocking_cube seed 27, with base poses drawn on the robot's side first: the robot
// stopped against the wall and every action after failed there). MoveTo re-plans instead.
TEST(ResumedRoute, AJoinThatRunsIntoFurnitureIsRePlanned) {
  world::SceneSpec spec = scene();
  spec.objects.clear();
  spec.events.clear();
  spec.regions = {{"goal_zone", {1.8, -0.3, 0.0}, {2.4, 0.3, 0.3}}};
  for (const double y : {-1.7, 1.7}) {
    world::FurnitureSpec wall;
    wall.name = y < 0 ? "wall_left" : "wall_right";
    wall.size = {0.1, 2.6, 0.8};
    wall.position = {0.0, y, 0.4};
    spec.furniture.push_back(wall);
  }
  spec.robot.start = {-2.019, 0.435, 1.348};
  world::Simulation sim{spec};
  ManipulationContext ctx{sim, DomainParams{}};
  const world::Pose2 goal{1.65, -0.4, 0.0};  // the zone's centre ahead, left, within reach
  ctx.routes().set_route("goal_zone", Route{goal,
                                            {{-2.2, 0.298, 0.0}, {0.639, -0.072, 0.262}, goal},
                                            *ctx.place_point("goal_zone")});
  const std::vector<world::Pose2> rest =
      ctx.routes().remaining_route(*ctx.routes().route("goal_zone"));
  ASSERT_EQ(rest.size(), 3u) << "the robot stands within reach of the route: it is resumed";
  const auto hit = ctx.routes().furniture_in_the_way(rest, {});
  ASSERT_TRUE(hit.has_value()) << "the join to the route sweeps the doorway's wall";
  EXPECT_EQ(hit->body, "wall_right");
  EXPECT_EQ(hit->segment, 0u) << "on the join, not on the route as planned";

  bt::Tree tree{[&] { return sim.time(); }};
  auto& move =
      tree.adopt(std::make_unique<MoveToAction>(ctx, 0, "goal_zone"), "MoveTo(arm, goal_zone)");
  tree.set_root(move);
  const ActionRun run = tick_until_done(tree, sim, 30.0);
  ASSERT_EQ(status_name(run.last), "SUCCESS") << move.failure_reason();
  EXPECT_LT(world::planar_distance(sim.base_pose(), goal), 0.05);
  const world::Pose2 start = ctx.routes().route("goal_zone")->path.front();
  EXPECT_LT(world::planar_distance(start, spec.robot.start), 1e-9) << "re-planned from there";
}

struct MoverInTheWay : ::testing::Test {
  std::unique_ptr<world::Simulation> sim;
  std::unique_ptr<ManipulationContext> ctx;
  bt::Tree tree{[this] { return sim->time(); }};
  ArmDown* action = nullptr;
  void make(const world::SceneSpec& spec, DomainParams params = {}) {
    sim = std::make_unique<world::Simulation>(spec);
    ctx = std::make_unique<ManipulationContext>(*sim, params);
    action = &tree.adopt(std::make_unique<ArmDown>(*ctx), "ArmDown(arm)");
    tree.set_root(*action);
  }
};

TEST_F(MoverInTheWay, TheActionWaitsWhileTheMoverStandsInTheWayAndSucceedsOnceItHasLeft) {
  constexpr double kLeaves = 3.0;
  make(cart_scene(kLeaves));
  const ActionRun run = tick_until_done(tree, *sim, 10.0);
  EXPECT_TRUE(run.running_throughout(0.0, kLeaves)) << "RUNNING, never FAILURE, while it waits";
  ASSERT_EQ(status_name(run.last), "SUCCESS")
      << "at t = " << run.ended_at << " s: " << action->failure_reason();
  // The first motion stopped short of the cart within its first half second (the arm pitches
  // at 1 rad/s and meets the cart's top well before 0.6 rad); from then on the step ran again
  // every 0.5 s, and was stopped again while the cart stood there.
  ASSERT_GE(action->issued_at.size(), 5u);
  EXPECT_LT(action->issued_at[1], 1.0);
  for (std::size_t i = 2; i < action->issued_at.size(); ++i) {
    EXPECT_NEAR(action->issued_at[i] - action->issued_at[i - 1], 0.5, 0.051) << "run " << i;
  }
  EXPECT_GT(run.ended_at, kLeaves) << "it could not get down before the cart left";
  EXPECT_LT(run.ended_at, kLeaves + 2.0) << "and did soon after";
  EXPECT_GE(action->issued_at.back(), kLeaves) << "the run that got through";
  EXPECT_EQ(sim->joint_positions("arm"), kArmDown);
  EXPECT_EQ(action->failure_reason(), "");
}

TEST_F(MoverInTheWay, AMoverThatStaysMakesTheActionFailAfterTheWaitTimeout) {
  DomainParams params;
  params.wait_timeout = 2.0;
  make(cart_scene(std::nullopt), params);
  const ActionRun run = tick_until_done(tree, *sim, 20.0);
  ASSERT_EQ(status_name(run.last), "FAILURE");
  ASSERT_GE(action->issued_at.size(), 2u)
      << "failed at t = " << run.ended_at << " s without waiting: " << action->failure_reason();
  const double first_blocked = action->issued_at[1] - 0.5;  // the wait began half a second earlier
  EXPECT_TRUE(run.running_throughout(0.0, first_blocked + params.wait_timeout));
  EXPECT_GT(run.ended_at, first_blocked + params.wait_timeout);
  EXPECT_LT(run.ended_at, first_blocked + params.wait_timeout + 0.6);
  EXPECT_THAT(action->failure_reason(), StartsWith("arm 'arm' would hit 'cart'"));
  EXPECT_THAT(action->failure_reason(), HasSubstr("waited 2 s"));
}

TEST_F(MoverInTheWay, FurnitureInTheWayFailsTheActionAtOnce) {
  make(cart_scene(std::nullopt, /*as_furniture=*/true));
  const ActionRun run = tick_until_done(tree, *sim, 10.0);
  ASSERT_EQ(status_name(run.last), "FAILURE");
  EXPECT_LT(run.ended_at, 1.0) << "furniture does not move away: no waiting";
  EXPECT_EQ(action->issued_at.size(), 1u);
  EXPECT_THAT(action->failure_reason(), HasSubstr("would hit 'table'"));
}

// The same with the domain's own Pick. scene() without the rolled ball, only the cube: a
// cleaner (a 15 cm box, kinematic, in the air) comes in from the left while the arm swings
// towards the cube, stops right over the arm's way to the pre-grasp, and leaves again at
// `leaves_at`. Nothing blocks the straight joint-space line when the Pick plans it, so the arm
// runs into the cleaner on its way (at about 0.8 s), and waits for it to leave.
world::SceneSpec cleaner_scene(double leaves_at) {
  world::SceneSpec s = scene();
  s.events.clear();
  s.objects.resize(1);  // the cube
  world::MoverSpec cleaner;
  cleaner.name = "cleaner";
  cleaner.shape = world::Shape::box(0.15, 0.15, 0.15);
  cleaner.waypoints = {{0.45, 2.0, 0.25}, {0.45, 0.45, 0.25}, {0.45, 2.0, 0.25}};
  cleaner.speed = 5.0;
  world::EventSpec stop;
  stop.name = "stop";
  stop.kind = world::EventSpec::Kind::StopMover;
  stop.target = "cleaner";
  world::FactSpec there;
  there.kind = world::FactSpec::Kind::MoverAt;
  there.object = "cleaner";
  there.value = 1;
  stop.when = there;
  world::EventSpec go;
  go.name = "go";
  go.kind = world::EventSpec::Kind::StartMover;
  go.target = "cleaner";
  go.at_time = leaves_at;
  s.movers = {cleaner};
  s.events = {stop, go};
  return s;
}

// Ticks a Pick of the cube while the cleaner stands in its way until `kLeaves`; expects it to
// wait, then grasp.
void expect_pick_waits_for_the_cleaner(const double kLeaves, bool straight_lines_only) {
  world::Simulation sim(cleaner_scene(kLeaves));
  ManipulationContext ctx(sim, DomainParams{});
  bt::Tree tree{[&sim] { return sim.time(); }};
  auto& pick = tree.adopt(std::make_unique<PickAction>(ctx, 0, "cube", GraspFamily::TopDown),
                          "Pick(arm, cube)");
  tree.set_root(pick);
  // Tick like the executive (then advance 50 ms); note when the arm stood still with the
  // cleaner parked in front of it.
  bt::Status last = bt::Status::Idle;
  double stopped_from = -1.0, stopped_until = -1.0;
  std::vector<double> q_before = sim.joint_positions("arm");
  while (sim.time() < 10.0) {
    last = tree.tick();
    if (last == bt::Status::Failure || last == bt::Status::Success) break;
    const bool parked = sim.mover_position("cleaner").y() < 0.5;
    if (parked && sim.joint_positions("arm") == q_before) {
      if (stopped_from < 0) stopped_from = sim.time();
      stopped_until = sim.time();
    }
    q_before = sim.joint_positions("arm");
    sim.advance(0.05);
  }
  EXPECT_EQ(status_name(last), "SUCCESS")
      << "at t = " << sim.time() << " s: " << pick.failure_reason();
  ASSERT_GT(stopped_from, 0.0) << "the arm never stood blocked by the cleaner";
  EXPECT_LT(stopped_from, kLeaves) << "the arm was stopped by the cleaner before it left";
  EXPECT_GE(stopped_until, kLeaves) << "and stood still until it had left";
  EXPECT_EQ(sim.held_object("arm"), "cube");
  if (straight_lines_only) {
    EXPECT_EQ(ctx.stats().arm_plans, 0u) << "straight lines only: no motion planner in the way";
  }
}

TEST(MoverInTheWayOfPick, ThePickWaitsWhileTheCleanerStandsInItsWayAndGrasps) {
  expect_pick_waits_for_the_cleaner(1.0, /*straight_lines_only=*/true);
}

// The cleaner still stands over the pre-grasp when the blocked step runs again: planning the
// arm's motion fails against it, and that is more waiting too, not a failed Pick.
TEST(MoverInTheWayOfPick, ThePickWaitsEvenWhileTheCleanerStandsWhereTheArmMustGo) {
  expect_pick_waits_for_the_cleaner(3.0, /*straight_lines_only=*/false);
}

}  // namespace
}  // namespace pabt::planner::manipulation
