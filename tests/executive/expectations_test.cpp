// The expect: checks: glob patterns, and each kind of fact against a hand-made run report.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "bt/ppa_fallback.hpp"
#include "bt/sequence.hpp"
#include "executive/expectations.hpp"

namespace pabt::executive {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

TEST(GlobMatch, StarMatchesAnyRun) {
  EXPECT_TRUE(glob_match("Pick", "Pick"));
  EXPECT_FALSE(glob_match("Pick", "PickSide"));
  EXPECT_TRUE(glob_match("Pick*", "PickSide(arm, cube)"));
  EXPECT_TRUE(glob_match("Place(arm, cube, goal_zone#*)", "Place(arm, cube, goal_zone#12)"));
  EXPECT_FALSE(glob_match("Place(arm, cube, goal_zone#*)", "Place(arm, ball, goal_zone#1)"));
  EXPECT_TRUE(glob_match("*", ""));
  EXPECT_TRUE(glob_match("*(*)", "GoTo(push(ball))"));
  EXPECT_FALSE(glob_match("a*b", "acd"));
}

struct Fixture : ::testing::Test {
  RunReport report;
  bt::Tree tree;
  Expectations expect;

  void SetUp() override {
    expect.mark = {"s.yaml", 30, 3};
    report.outcome = Outcome::GoalReached;
    report.sim_time = 20.0;
    report.planner.expansions = 5;
    auto act = [](double t, ActionEvent::Kind k, const char* name, bool achieved = false) {
      ActionEvent e{t, k, name, "", ""};
      e.goal_achieved = achieved;
      return e;
    };
    using K = ActionEvent::Kind;
    report.actions = {act(1, K::Started, "MoveTo(arm, cube)"),
                      act(2, K::Halted, "MoveTo(arm, cube)", true),
                      act(2, K::Started, "Pick(arm, cube)"),
                      act(4, K::Succeeded, "Pick(arm, cube)"),
                      act(5, K::Started, "MoveTo(arm, bin#1)"),
                      act(6, K::Halted, "MoveTo(arm, bin#1)"),
                      act(9, K::Started, "Place(arm, cube, bin#1)"),
                      act(10, K::Halted, "Place(arm, cube, bin#1)", true)};
    report.world_events = {{5.5, world::Report::Type::Event, "throw", "TakeHeldObject", ""},
                           {3.0, world::Report::Type::Fault, "slip", "Slip", ""}};
    planner::RefineResult expanded;
    expanded.kind = planner::RefineResult::Kind::Expanded;
    expanded.expansion = planner::ExpansionReport{};
    expanded.expansion->condition = planner::parse_literal("holding(arm, cube)");
    report.refinements = {{0.0, expanded}};
  }
  ExpectedFact fact(ExpectedFact::Kind k, std::string name = {},
                    std::vector<std::string> names = {}) {
    return {k, std::move(name), std::move(names), {"s.yaml", 40, 7}};
  }
};

TEST_F(Fixture, MetExpectationsGiveNothing) {
  using K = ExpectedFact::Kind;
  expect.outcome = Outcome::GoalReached;
  expect.max_sim_time = 30;
  expect.min_expansions = 5;
  expect.facts = {fact(K::Halted, "MoveTo(arm, bin#*)"),
                  fact(K::Started, "Pick*"),
                  fact(K::NeverStarted, "PushAside(*)"),
                  fact(K::Completed, "Place(*)"),
                  fact(K::EventFired, "throw"),
                  fact(K::FaultFired, "slip"),
                  fact(K::NoExpansionAfter, "throw"),
                  fact(K::ActionOrder, {}, {"MoveTo(arm, cube)", "Pick*", "Place(*)"})};
  EXPECT_THAT(unmet_expectations(expect, report, tree), IsEmpty());
}

TEST_F(Fixture, EachUnmetFactIsOneLineAtItsPlace) {
  using K = ExpectedFact::Kind;
  expect.outcome = Outcome::Unachievable;
  expect.max_expansions = 2;
  expect.facts = {fact(K::NeverStarted, "Pick(*)"), fact(K::NoExpansionAfter, "gust"),
                  fact(K::ActionOrder, {}, {"Place(*)", "Pick*"}),
                  fact(K::Completed, "MoveTo(arm, bin#1)")};
  const auto unmet = unmet_expectations(expect, report, tree);
  ASSERT_EQ(unmet.size(), 6u);
  EXPECT_EQ(unmet[0], "s.yaml:30:3: expected outcome unachievable, got goal_reached");
  EXPECT_EQ(unmet[1], "s.yaml:30:3: expected at most 2 expansions, made 5");
  EXPECT_EQ(unmet[2],
            "s.yaml:40:7: expected action 'Pick(*)' never to start, but 'Pick(arm, cube)' started "
            "at 2.0 s");
  EXPECT_THAT(unmet[3], HasSubstr("expected no expansion after 'gust', which never fired"));
  EXPECT_THAT(unmet[4], HasSubstr("'Pick*' did not complete after the ones before it"));
  EXPECT_THAT(unmet[5], HasSubstr("expected action 'MoveTo(arm, bin#1)' to complete"))
      << "a preempted halt is not a completion";
}

TEST_F(Fixture, FallbackOverReadsTheFinalTree) {
  auto& pick = tree.action("Pick(arm, cube)", {}, "Pick");
  auto& side = tree.action("PickSide(arm, cube)", {}, "PickSide");
  auto& ppa = tree.create<bt::PpaFallback>(
      "holding(arm, cube)",
      {&tree.condition("holding(arm, cube)", [] { return false; }),
       &tree.create<bt::Sequence>("a", {&pick}), &tree.create<bt::Sequence>("b", {&side})});
  tree.set_root(ppa);
  using K = ExpectedFact::Kind;
  expect.facts = {fact(K::FallbackOver, {}, {"Pick", "PickSide"})};
  EXPECT_THAT(unmet_expectations(expect, report, tree), IsEmpty());
  expect.facts = {fact(K::FallbackOver, {}, {"Pick", "Pick"})};
  EXPECT_THAT(unmet_expectations(expect, report, tree),
              ElementsAre(HasSubstr("no PPA subtree has exactly those alternatives")));
}

TEST_F(Fixture, AnUnachievableConditionMayUseAWildcard) {
  report.outcome = Outcome::Unachievable;
  report.unachievable_condition = planner::parse_literal("arm_ok(left)");
  expect.outcome = Outcome::Unachievable;
  expect.unachievable_condition = planner::Literal{"arm_ok", {"*"}};  // as the docs write it
  EXPECT_THAT(unmet_expectations(expect, report, tree), IsEmpty());
  expect.unachievable_condition = planner::Literal{"arm_ok", {"right"}};
  EXPECT_THAT(unmet_expectations(expect, report, tree),
              ElementsAre("s.yaml:30:3: expected the run to name 'arm_ok(right)' unachievable, "
                          "but it named 'arm_ok(left)'"));
}

TEST_F(Fixture, CountsTheFirstActionTheFailureClassAndExpansionsOfOneCondition) {
  report.planner.conflicts = 2;
  report.planner.priority_moves = 5;
  report.outcome = Outcome::Livelock;
  report.failure_class = "livelock";
  expect.min_conflicts = 1;
  expect.max_conflicts = 2;
  expect.max_priority_moves = 5;
  expect.first_action = "MoveTo(arm, *)";
  expect.failure_class = "live*";
  expect.expansions_of = {{"holding(*)", 1, 1, {"s.yaml", 50, 5}}};
  EXPECT_THAT(unmet_expectations(expect, report, tree), IsEmpty());

  expect.min_conflicts = 3;
  expect.min_priority_moves = 6;
  expect.first_action = "Pick(*)";
  expect.failure_class = "unachievable:*";
  expect.expansions_of = {{"path_clear(*)", 1, std::nullopt, {"s.yaml", 50, 5}}};
  EXPECT_THAT(unmet_expectations(expect, report, tree),
              ElementsAre("s.yaml:30:3: expected failure class 'unachievable:*', got 'livelock'",
                          "s.yaml:30:3: expected at least 3 conflicts, got 2",
                          "s.yaml:30:3: expected at least 6 priority moves, got 5",
                          "s.yaml:50:5: expected at least 1 expansions of 'path_clear(*)', got 0",
                          "s.yaml:30:3: expected the first action to be 'Pick(*)', but it was "
                          "'MoveTo(arm, cube)'"));
}

}  // namespace
}  // namespace pabt::executive
