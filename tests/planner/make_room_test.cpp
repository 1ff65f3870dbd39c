// Making room in an occupied goal region: Place binds a placement where the object fits once
// the occupant is gone and asks for `room_for` first; MakeRoom carries the occupant to a spot
// that blocks nothing; a region too small for the object even when empty stays unachievable.

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "bt/tree.hpp"
#include "domain_achievers.hpp"
#include "planner/manipulation/arm_actions.hpp"
#include "planner/manipulation/make_room.hpp"
#include "planner/manipulation/manipulation_domain.hpp"
#include "world/simulation.hpp"

namespace pabt::planner::manipulation {
namespace {

using ::testing::HasSubstr;

world::ObjectSpec cube_at(std::string name, double x, double y, double size = 0.05) {
  world::ObjectSpec o;
  o.name = std::move(name);
  o.shape = world::Shape::box(size, size, size);
  o.position = {x, y, size / 2};
  return o;
}

// The robot at the origin; `spot`, an 8 cm square for a centre 0.6 m ahead of it, holds the
// occupant, so that no 5 cm cube fits beside it; `tiny` is a 4 cm square no 5 cm cube fits in
// even when its pebble is gone; `zone`, behind the robot, is a free region.
world::SceneSpec occupied_spot() {
  world::SceneSpec s;
  s.base_dir = std::string(PABT_SOURCE_DIR) + "/scenarios";
  s.robot.urdf = "robots/single_arm.urdf";
  s.robot.arm_start = {{"arm", {0.0, -1.2, 2.4, 0.3}}};
  s.objects = {cube_at("cube", -1.5, 1.5), cube_at("occupant", 0.6, 0.3),
               cube_at("pebble", 2.0, -1.0, 0.03)};
  s.regions = {{"spot", {0.56, 0.26, 0.0}, {0.64, 0.34, 0.3}},
               {"tiny", {1.98, -1.02, 0.0}, {2.02, -0.98, 0.3}},
               {"zone", {-0.9, -0.9, 0.0}, {-0.3, 0.9, 0.3}}};
  return s;
}

struct OccupiedSpot : ::testing::Test {
  world::SceneSpec spec = occupied_spot();
  world::Simulation sim{spec};
  ManipulationContext ctx{sim, DomainParams{}};
  Domain domain = make_manipulation_domain(ctx);
  bool holds(const char* text) { return domain.bind(parse_literal(text))(); }
  std::vector<ActionInstance> achievers(const char* text, std::string* why = nullptr) {
    return testing::achievers_of(domain, text, why);
  }
};

std::vector<std::string> names(const std::vector<Literal>& literals) {
  std::vector<std::string> out;
  for (const Literal& l : literals)
    out.push_back(l.to_string());
  return out;
}

TEST_F(OccupiedSpot, APlaceIntoTheOccupiedSpotBindsItWhereTheCubeFitsAndAsksForRoomFirst) {
  sim.step(24);
  const auto alts = achievers("in_region(cube, spot)");
  ASSERT_EQ(alts.size(), 1u);
  EXPECT_EQ(alts[0].name, "Place(arm, cube, spot#1)");
  EXPECT_EQ(names(alts[0].preconditions),
            (std::vector<std::string>{"room_for(cube, spot#1)", "arm_ok(arm)", "holding(arm, cube)",
                                      "reachable(arm, spot#1)"}))
      << "room is made while the hand is still free";
  const auto centre = ctx.place_point("spot#1");
  ASSERT_TRUE(centre.has_value());
  EXPECT_GE(centre->x(), 0.56);
  EXPECT_LE(centre->x(), 0.64);
  EXPECT_GE(centre->y(), 0.26);
  EXPECT_LE(centre->y(), 0.34);
  EXPECT_FALSE(holds("room_for(cube, spot#1)"));
  EXPECT_EQ(placement_occupant(ctx, "cube", "spot#1"), "occupant");
}

TEST_F(OccupiedSpot, MakeRoomCarriesTheOccupantOffWithTheHandThatHoldsIt) {
  sim.step(24);
  ASSERT_EQ(achievers("in_region(cube, spot)").size(), 1u);
  const auto alts = achievers("room_for(cube, spot#1)");
  ASSERT_EQ(alts.size(), 1u);
  EXPECT_EQ(alts[0].name, "MakeRoom(arm, occupant, cube, spot#1)");
  EXPECT_EQ(names(alts[0].preconditions),
            (std::vector<std::string>{"arm_ok(arm)", "holding(arm, occupant)"}));
  EXPECT_EQ(names(alts[0].adds),
            (std::vector<std::string>{"room_for(cube, spot#1)", "hand_empty(arm)"}));
  EXPECT_EQ(names(alts[0].deletes), (std::vector<std::string>{"holding(arm, occupant)"}));
  std::string why;
  EXPECT_TRUE(achievers("room_for(cube, zone)", &why).empty());
  EXPECT_THAT(why, HasSubstr("'zone' is not a bound placement"));
}

TEST_F(OccupiedSpot, AFreeRegionNeedsNoRoomMade) {
  sim.step(24);
  const auto alts = achievers("in_region(cube, zone)");
  ASSERT_EQ(alts.size(), 1u);
  EXPECT_EQ(alts[0].preconditions.front().to_string(), "arm_ok(arm)");
}

// The goal is truly impossible when the object does not fit even in the empty region: no
// MakeRoom is offered for it, and the reason says so.
TEST_F(OccupiedSpot, ARegionTooSmallEvenWhenEmptyStaysUnachievable) {
  sim.step(24);
  std::string why;
  EXPECT_TRUE(achievers("in_region(cube, tiny)", &why).empty());
  EXPECT_THAT(why, HasSubstr("no collision-free placement of 'cube' fits in 'tiny'"));
  EXPECT_THAT(why, HasSubstr("even with the region emptied"));
}

TEST_F(OccupiedSpot, AnAsideSpotKeepsClearOfTheEmptiedPlacementAndOfEveryRegion) {
  EXPECT_TRUE(clear_of_emptied_placements(ctx, {0.6, 0.3})) << "nothing is bound to be emptied";
  ASSERT_EQ(achievers("in_region(cube, zone)").size(), 1u);
  EXPECT_TRUE(clear_of_emptied_placements(ctx, {-0.6, 0.0}))
      << "a placement in a free region is not one to be emptied";
  sim.step(24);
  ASSERT_EQ(achievers("in_region(cube, spot)").size(), 1u);  // spot#1, about (0.6, 0.3)
  EXPECT_FALSE(clear_of_emptied_placements(ctx, {0.6, -0.2}))
      << "0.5 m from the placement: the base must stand there to reach it";
  EXPECT_TRUE(clear_of_emptied_placements(ctx, {0.2, -0.6}));
  EXPECT_TRUE(keeps_room_clear(ctx, "occupant", {0.2, -0.6}));
  EXPECT_FALSE(keeps_room_clear(ctx, "occupant", {-0.5, 0.0})) << "inside zone";
  EXPECT_FALSE(keeps_room_clear(ctx, "occupant", {-0.28, 0.0}))
      << "the centre is out of zone, its footprint is not";
}

struct ActionRun {
  bt::Status last = bt::Status::Idle;
};

ActionRun tick_until_done(bt::Tree& tree, world::Simulation& sim, double max_seconds) {
  ActionRun run;
  while (sim.time() < max_seconds) {
    run.last = tree.tick();
    if (run.last == bt::Status::Success || run.last == bt::Status::Failure) break;
    sim.advance(0.05);
  }
  return run;
}

// Picks the occupant, then runs `put_down` (a MakeRoom or a plain PutDown) to its end.
void pick_the_occupant_and_put_it_down(world::Simulation& sim, ManipulationContext& ctx,
                                       const ActionInstance& put_down) {
  bt::Tree tree{[&sim] { return sim.time(); }};
  auto& pick = tree.adopt(std::make_unique<PickAction>(ctx, 0, "occupant", GraspFamily::Any),
                          "Pick(arm, occupant)");
  tree.set_root(pick);
  ASSERT_EQ(tick_until_done(tree, sim, 60.0).last, bt::Status::Success) << pick.failure_reason();
  ASSERT_EQ(sim.held_object("arm"), "occupant");
  bt::Tree second{[&sim] { return sim.time(); }};
  second.set_root(second.adopt(put_down.make_action(), put_down.name));
  ASSERT_EQ(tick_until_done(second, sim, 120.0).last, bt::Status::Success);
  EXPECT_FALSE(sim.held_object("arm").has_value());
}

// The whole remedy on the world: pick the occupant, MakeRoom puts it down where it blocks
// nothing, and then there is room for the cube in the spot.
TEST_F(OccupiedSpot, PickThenMakeRoomLeavesRoomForTheCube) {
  sim.step(24);
  ASSERT_EQ(achievers("in_region(cube, spot)").size(), 1u);
  const auto make_room = achievers("room_for(cube, spot#1)");
  ASSERT_EQ(make_room.size(), 1u);
  ASSERT_TRUE(holds("reachable(arm, occupant)"));
  pick_the_occupant_and_put_it_down(sim, ctx, make_room[0]);
  EXPECT_TRUE(holds("room_for(cube, spot#1)"));
  const Eigen::Vector3d at = sim.object_pose("occupant").translation();
  EXPECT_GE((at.head<2>() - Eigen::Vector2d(0.6, 0.3)).norm(),
            DomainParams{}.make_room_clearance - 0.05);
  for (const char* region : {"spot", "tiny", "zone"})
    EXPECT_FALSE(sim.in_region("occupant", region)) << region;
}

// `room_for` holds as soon as the occupant is lifted, so the tree may preempt the MakeRoom and
// empty the hand with a plain PutDown (for the Pick of the cube): that one must not put the
// occupant back in the way either.
TEST_F(OccupiedSpot, APlainPutDownOfTheLiftedOccupantKeepsClearOfThePlacement) {
  sim.step(24);
  ASSERT_EQ(achievers("in_region(cube, spot)").size(), 1u);
  ASSERT_FALSE(holds("room_for(cube, spot#1)"));
  // Bound while the hand holds the occupant, as the tree binds it.
  bt::Tree tree{[this] { return sim.time(); }};
  tree.set_root(tree.adopt(std::make_unique<PickAction>(ctx, 0, "occupant", GraspFamily::Any),
                           "Pick(arm, occupant)"));
  ASSERT_EQ(tick_until_done(tree, sim, 60.0).last, bt::Status::Success);
  EXPECT_TRUE(holds("room_for(cube, spot#1)")) << "lifted: no longer where the cube goes";
  const auto put_down = achievers("hand_empty(arm)");
  ASSERT_EQ(put_down.size(), 1u);
  EXPECT_EQ(put_down[0].name, "PutDown(arm, occupant)");
  bt::Tree second{[this] { return sim.time(); }};
  second.set_root(second.adopt(put_down[0].make_action(), put_down[0].name));
  ASSERT_EQ(tick_until_done(second, sim, 120.0).last, bt::Status::Success);
  EXPECT_TRUE(holds("room_for(cube, spot#1)"));
  const Eigen::Vector3d at = sim.object_pose("occupant").translation();
  EXPECT_GE((at.head<2>() - Eigen::Vector2d(0.6, 0.3)).norm(),
            DomainParams{}.make_room_clearance - 0.05);
}

}  // namespace
}  // namespace pabt::planner::manipulation
