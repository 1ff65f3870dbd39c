// Conflict and priority increase, the classic case: the robot holds the cube, and the sphere
// blocks the way to the goal region; to move the sphere away it needs the free hand, so it
// must put the cube down first. The resulting tree (golden DOT) has the put-down subtree ahead
// of the pick that needed the free hand, and the clearing of the way ahead of "holding the
// cube"; executing it reaches the goal.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../bt/golden.hpp"
#include "bt/dot_export.hpp"
#include "bt/ppa_fallback.hpp"
#include "bt/traversal.hpp"
#include "example_domains.hpp"
#include "planner/pabt_planner.hpp"
#include "strips_world.hpp"

namespace pabt::planner {
namespace {

using ::testing::ElementsAre;
using testing::L;

struct CubeAndSphere : ::testing::Test {
  testing::StripsWorld world;
  Domain domain;
  bt::Tree tree{[] { return 0.0; }};
  void SetUp() override {
    world.facts = {L("holding(cube)")};  // the sphere blocks the way: no path_clear(goal)
    domain = testing::make_strips_domain(world, testing::cube_and_sphere_actions());
  }
};

// Position in tick (depth-first) order of the first leaf with this name (a condition or an
// action; PPA subtrees and alternatives carry the same names).
std::size_t tick_position(const bt::Tree& tree, const std::string& name) {
  std::size_t i = 0, found = SIZE_MAX;
  bt::for_each_preorder(static_cast<const bt::Node&>(*tree.root()),
                        [&](const bt::Node& n, std::size_t) {
                          const bool leaf = n.children().empty();
                          if (found == SIZE_MAX && leaf && n.name() == name) found = i;
                          ++i;
                        });
  return found;
}

TEST_F(CubeAndSphere, PutDownMovesAheadAndTheGoalIsReached) {
  PabtPlanner planner(tree, domain);
  planner.initialize({L("in_region(cube, goal)")});
  const auto outcome = testing::run_until_done(tree, planner);
  ASSERT_TRUE(outcome.success) << (outcome.unachievable ? outcome.unachievable->reason : "timeout");

  // The cube is put down next to the sphere, so after moving the sphere aside the robot is
  // still near the cube: no trip back.
  EXPECT_THAT(world.done(),
              ElementsAre("MoveTo(sphere)", "PutDown(cube)", "Pick(sphere)", "MoveAside(sphere)",
                          "Pick(cube)", "MoveTo(goal)", "Place(cube, goal)"));
  EXPECT_TRUE(world.holds(L("in_region(cube, goal)")));

  // Exactly one conflict: PutDown(cube) undoes holding(cube), which the goal's sequence needs.
  EXPECT_EQ(planner.stats().conflicts, 1u);
  const ExpansionReport* conflicted = nullptr;
  for (const auto& r : outcome.refinements) {
    if (r.expansion && r.expansion->conflict) conflicted = &*r.expansion;
  }
  ASSERT_NE(conflicted, nullptr);
  EXPECT_EQ(conflicted->condition.to_string(), "hand_empty");
  EXPECT_EQ(conflicted->conflict->action, "PutDown(cube)");
  EXPECT_EQ(conflicted->conflict->deleted, "holding(cube)");
  EXPECT_TRUE(conflicted->conflict_resolved);
  EXPECT_FALSE(conflicted->moves.empty());

  // In tick order: the put-down subtree comes before the pick that needed the free hand, and
  // clearing the way comes before holding the cube.
  EXPECT_LT(tick_position(tree, "hand_empty"), tick_position(tree, "Pick(sphere)"));
  EXPECT_LT(tick_position(tree, "path_clear(goal)"), tick_position(tree, "holding(cube)"));
  pabt::testing::expect_matches_golden(
      bt::to_dot(tree, {.graph_name = "cube_and_sphere", .title = "after the run"}),
      std::string(PABT_TEST_DATA_DIR) + "/cube_and_sphere.dot");
}

TEST_F(CubeAndSphere, ConflictFreeDomainNeedsNoMoves) {
  world.facts = {L("holding(cube)"), L("path_clear(goal)")};
  PabtPlanner planner(tree, domain);
  planner.initialize({L("in_region(cube, goal)")});
  const auto outcome = testing::run_until_done(tree, planner);
  ASSERT_TRUE(outcome.success);
  EXPECT_THAT(world.done(), ElementsAre("MoveTo(goal)", "Place(cube, goal)"));
  EXPECT_EQ(planner.stats().conflicts, 0u);
}

// The rearrangement case (50 cubes, seed 3): cube `a`, already in the bin, blocks the way to
// the bin, so the way to place `b` is cleared by picking `a` (which undoes `in(a, bin)`, a goal
// to the left) and setting it aside within the bin. That is a conflict between goals: `in(b,
// bin)` moves ahead of `in(a, bin)` whole (move_goal_ahead), and once it holds, going to `c`
// conflicts with nothing. (Before guards, `near(bin)` was hoisted bare to the root, the MoveTo(c)
// subtree climbed ahead of it, and the robot drove between `c` and the bin.)
std::vector<testing::GroundAction> binned_blocker_actions() {
  return {
      {"MoveTo(bin)", "MoveTo", {L("path_clear(bin)")}, {L("near(bin)")}, {L("near(*)")}},
      {"MoveTo(bin2)", "MoveTo", {}, {L("near(bin2)")}, {L("near(*)")}},
      {"MoveTo(a)", "MoveTo", {}, {L("near(a)")}, {L("near(*)")}},
      {"MoveTo(b)", "MoveTo", {}, {L("near(b)")}, {L("near(*)")}},
      {"MoveTo(c)", "MoveTo", {}, {L("near(c)")}, {L("near(*)")}},
      {"Pick(a)", "Pick", {L("near(a)")}, {L("holding(a)")}, {L("in(a, bin)")}},
      {"Pick(b)", "Pick", {L("near(b)")}, {L("holding(b)")}, {}},
      {"Pick(c)", "Pick", {L("near(c)")}, {L("holding(c)")}, {}},
      {"MoveAside(a)",
       "MoveAside",
       {L("holding(a)")},
       {L("path_clear(bin)"), L("in(a, bin)")},
       {L("holding(a)")},
       1.0,
       0,
       {"path_clear"}},
      {"Place(b, bin)",
       "Place",
       {L("holding(b)"), L("near(bin)")},
       {L("in(b, bin)")},
       {L("holding(b)")}},
      {"Place(c, bin2)",
       "Place",
       {L("holding(c)"), L("near(bin2)")},
       {L("in(c, bin2)")},
       {L("holding(c)")}},
  };
}

TEST(Conflict, AGoalWhoseWayAnEarlierGoalBlocksGoesFirstAndLaterGoalsDoNotConflict) {
  testing::StripsWorld world;
  world.facts = {L("in(a, bin)")};
  const Domain domain = testing::make_strips_domain(world, binned_blocker_actions());
  bt::Tree tree{[] { return 0.0; }};
  PabtPlanner planner(tree, domain);
  planner.initialize({L("in(a, bin)"), L("in(b, bin)"), L("in(c, bin2)")});
  const auto outcome = testing::run_until_done(tree, planner);
  ASSERT_TRUE(outcome.success) << (outcome.unachievable ? outcome.unachievable->reason
                                                        : "no success in 200 ticks");
  EXPECT_THAT(world.done(), ElementsAre("MoveTo(b)", "Pick(b)", "MoveTo(a)", "Pick(a)",
                                        "MoveAside(a)", "MoveTo(bin)", "Place(b, bin)", "MoveTo(c)",
                                        "Pick(c)", "MoveTo(bin2)", "Place(c, bin2)"));
  // One conflict (Pick(a) undoes in(a, bin)); going to c conflicts with nothing.
  EXPECT_EQ(planner.stats().conflicts, 1u);
  // The goals' order changed, and nothing stands at the root but the goals.
  const auto& root = *tree.root();
  ASSERT_EQ(root.children().size(), 3u);
  EXPECT_EQ(root.children()[0]->name(), "in(b, bin)");
  EXPECT_EQ(root.children()[1]->name(), "in(a, bin)");
  EXPECT_EQ(root.children()[2]->name(), "in(c, bin2)");
}

// A subtree that conflicts only with a condition above its Sequence climbs from where it is:
// it passes no sibling it does not conflict with. Here the sphere's MoveAside applies only
// while the sphere blocks the way (`blocks(sphere)`, its first precondition); the
// `holding(sphere)` subtree carries the put-down of the cube up to the goal's level, and must
// not take the place of `blocks(sphere)` on its way: it would then pick the sphere for a way
// that no longer applies (tests/scenarios/robust/two_blockers.yaml).
TEST_F(CubeAndSphere, AClimbingSubtreePassesNoSiblingItDoesNotConflictWith) {
  std::vector<testing::GroundAction> actions = testing::cube_and_sphere_actions();
  for (testing::GroundAction& a : actions) {
    if (a.name == "MoveAside(sphere)") a.pre.insert(a.pre.begin(), L("blocks(sphere)"));
  }
  world.facts = {L("holding(cube)"), L("blocks(sphere)")};
  domain = testing::make_strips_domain(world, actions);
  PabtPlanner planner(tree, domain);
  planner.initialize({L("in_region(cube, goal)")});
  const auto outcome = testing::run_until_done(tree, planner);
  ASSERT_TRUE(outcome.success) << (outcome.unachievable ? outcome.unachievable->reason : "timeout");
  EXPECT_EQ(planner.stats().conflicts, 1u);
  EXPECT_LT(tick_position(tree, "blocks(sphere)"), tick_position(tree, "holding(sphere)"))
      << "the guard of the alternative stays its first precondition";
  EXPECT_LT(tick_position(tree, "path_clear(goal)"), tick_position(tree, "holding(cube)"));
}

TEST(Conflict, FindsADeletedConditionToTheLeftAtAnyLevel) {
  testing::StripsWorld world;
  const Domain domain = testing::make_strips_domain(
      world, {{"a", "A", {}, {L("p")}, {}}, {"b", "B", {}, {L("q")}, {}}});
  bt::Tree tree;
  PabtPlanner planner(tree, domain);
  auto& root = planner.initialize({L("p"), L("q")});
  const auto& q = *root.children()[1];
  EXPECT_FALSE(find_conflict(q, {{"undo p", {}, {L("p")}}}, planner.literals()) == std::nullopt);
  EXPECT_TRUE(find_conflict(q, {{"undo r", {}, {L("r")}}}, planner.literals()) == std::nullopt);
  // An action does not conflict with what it adds itself (MoveTo(x) deletes near(*)).
  EXPECT_TRUE(find_conflict(q, {{"re-add p", {L("p")}, {L("p")}}}, planner.literals()) ==
              std::nullopt);
  const auto& p = *root.children()[0];
  EXPECT_TRUE(find_conflict(p, {{"undo q", {}, {L("q")}}}, planner.literals()) == std::nullopt)
      << "q is to the right";
}

}  // namespace
}  // namespace pabt::planner
