// Goals whose order forces a conflict: two objects into the two bays of a dead-end alcove as
// narrow as the robot, listed outer bay first. Once `a` stands in the outer bay the way to the
// inner bay is shut, so reaching `in(b, inner)` means picking `a` again, which undoes the goal
// to its left. The priority increase must reorder the goals (b's goal ahead of a's, whole), not
// hoist b's `near(inner)` alone to the root: that made a passing state of b's goal a
// requirement of the whole run, and the robot drove between the inner bay and `a` for ever.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "planner/pabt_planner.hpp"
#include "strips_world.hpp"

namespace pabt::planner {
namespace {

using ::testing::ElementsAre;
using testing::GroundAction;
using testing::L;

std::vector<GroundAction> alcove_actions() {
  std::vector<GroundAction> actions = {
      {"MoveTo(inner)", "MoveTo", {L("path_clear(inner)")}, {L("near(inner)")}, {L("near(*)")}},
      {"MoveTo(outer)", "MoveTo", {}, {L("near(outer)")}, {L("near(*)")}},
  };
  for (const std::string x : {"a", "b"}) {
    actions.push_back({"MoveTo(" + x + ")", "MoveTo", {}, {L("near(" + x + ")")}, {L("near(*)")}});
    actions.push_back({"Pick(" + x + ")",
                       "Pick",
                       {L("near(" + x + ")"), L("hand_empty")},
                       {L("holding(" + x + ")")},
                       {L("hand_empty"), L("in(" + x + ", *)")}});
    actions.push_back({"PutDown(" + x + ")",
                       "PutDown",
                       {L("holding(" + x + ")")},
                       {L("hand_empty"), L("near(" + x + ")")},
                       {L("holding(" + x + ")")},
                       1.0,
                       0,
                       {"hand_empty"}});
    // Placing in the outer bay shuts the way to the inner one.
    actions.push_back({"Place(" + x + ", outer)",
                       "Place",
                       {L("holding(" + x + ")"), L("near(outer)")},
                       {L("in(" + x + ", outer)"), L("hand_empty")},
                       {L("holding(" + x + ")"), L("path_clear(inner)")},
                       1.0,
                       0,
                       {"in"}});
    actions.push_back({"Place(" + x + ", inner)",
                       "Place",
                       {L("holding(" + x + ")"), L("near(inner)")},
                       {L("in(" + x + ", inner)"), L("hand_empty")},
                       {L("holding(" + x + ")")},
                       1.0,
                       0,
                       {"in"}});
  }
  actions.push_back({"MoveAside(a)",
                     "MoveAside",
                     {L("holding(a)")},
                     {L("path_clear(inner)"), L("hand_empty"), L("near(a)")},
                     {L("holding(a)")},
                     1.0,
                     0,
                     {"path_clear"}});
  return actions;
}

TEST(ConflictOrder, AGoalThatUndoesAnEarlierGoalMovesAheadOfItWhole) {
  testing::StripsWorld world;
  world.facts = {L("hand_empty"), L("path_clear(inner)")};
  const Domain domain = testing::make_strips_domain(world, alcove_actions());
  bt::Tree tree{[] { return 0.0; }};
  PabtPlanner planner(tree, domain);
  planner.initialize({L("in(a, outer)"), L("in(b, inner)")});
  const auto outcome = testing::run_until_done(tree, planner);
  ASSERT_TRUE(outcome.success) << (outcome.unachievable ? outcome.unachievable->reason
                                                        : "no success in 200 ticks");
  EXPECT_TRUE(world.holds(L("in(a, outer)")));
  EXPECT_TRUE(world.holds(L("in(b, inner)")));
  // a is placed first (the order given), then moved aside to let b in, and placed again.
  EXPECT_THAT(world.done(),
              ElementsAre("MoveTo(a)", "Pick(a)", "MoveTo(outer)", "Place(a, outer)", "MoveTo(b)",
                          "Pick(b)", "MoveTo(a)", "PutDown(b)", "Pick(a)", "MoveAside(a)",
                          "Pick(b)", "MoveTo(inner)", "Place(b, inner)", "MoveTo(a)", "Pick(a)",
                          "MoveTo(outer)", "Place(a, outer)"));
  // The goals swapped places at the root; nothing was hoisted there on its own.
  const auto kids = tree.root()->children();
  ASSERT_EQ(kids.size(), 2u);
  EXPECT_EQ(kids[0]->name(), "in(b, inner)");
  EXPECT_EQ(kids[1]->name(), "in(a, outer)");
}

TEST(ConflictOrder, AGoalNeverMovesAheadOfASafetySubtree) {
  testing::StripsWorld world;
  world.facts = {L("hand_empty"), L("path_clear(inner)"), L("in(a, outer)")};
  const Domain domain = testing::make_strips_domain(world, alcove_actions());
  bt::Tree tree{[] { return 0.0; }};
  PabtPlanner planner(tree, domain);
  // `in(a, outer)` stands as a safety subtree here: b's goal may not pass it.
  planner.initialize({L("in(b, inner)")}, {&planner.make_condition(L("in(a, outer)"))});
  auto& goal = *tree.root()->children()[1];
  std::vector<PriorityMove> moves;
  EXPECT_FALSE(move_goal_ahead(tree, goal, {{"Pick(a)", {}, {L("in(a, *)")}}}, planner.literals(),
                               planner.safety_count(), moves));
  EXPECT_TRUE(moves.empty());
  EXPECT_EQ(tree.root()->children()[1], &goal);
}

}  // namespace
}  // namespace pabt::planner
