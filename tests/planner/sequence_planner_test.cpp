// The replanning baseline's plan search: optimal plans on the book's Example 7.3 and on the
// cube-and-sphere conflict case (where the order matters), clean failures with a reason on
// unachievable goals, its budgets, each literal's achievers computed once per search, and the
// static tree a plan compiles into.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>

#include "example_domains.hpp"
#include "planner/plan_tree.hpp"
#include "planner/relevant_actions.hpp"
#include "planner/sequence_planner.hpp"
#include "strips_world.hpp"

namespace pabt::planner {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using testing::L;

std::vector<std::string> names(const SequencePlan& plan) {
  std::vector<std::string> out;
  for (const PlanStep& s : plan.steps)
    out.push_back(s.instance.name);
  return out;
}

SearchOptions with(SearchHeuristic h) {
  SearchOptions o;
  o.heuristic = h;
  return o;
}

// A copy of `domain` whose templates count their instantiations, per goal literal.
Domain counting(const Domain& domain, std::map<std::string, int>& calls) {
  Domain d;
  for (const std::string& name : domain.predicate_names())
    d.add_predicate(*domain.predicate(name));
  for (ActionTemplate t : domain.templates()) {
    t.instantiate = [&calls, inner = t.instantiate](const Literal& goal) {
      ++calls[goal.to_string()];
      return inner(goal);
    };
    d.add_template(std::move(t));
  }
  return d;
}

// Ticks the tree until it returns SUCCESS or FAILURE (or `max_ticks`).
bt::Status run_tree(bt::Tree& tree, int max_ticks = 100) {
  for (int i = 0; i < max_ticks; ++i) {
    const bt::Status s = tree.tick();
    if (s != bt::Status::Running) return s;
  }
  return bt::Status::Running;
}

// ---- Example 7.3 -----------------------------------------------------------------------------

class Example7_3Search : public ::testing::TestWithParam<SearchHeuristic> {};

TEST_P(Example7_3Search, FindsTheShortestWay) {
  testing::StripsWorld world;
  world.facts = {L("at(s0)")};
  const Domain domain = testing::make_strips_domain(world, testing::example_7_3_actions());
  const SequencePlan plan = SequencePlanner(domain, with(GetParam())).plan({L("at(sg)")});
  ASSERT_TRUE(plan.found) << plan.reason;
  EXPECT_THAT(names(plan), ElementsAre("move(s0, s1)", "move(s1, s3)", "move(s3, sg)"));
  EXPECT_DOUBLE_EQ(plan.cost, 3.0);
  EXPECT_EQ(plan.length(), 3u);
  EXPECT_GT(plan.expanded_nodes, 0u);
  EXPECT_EQ(plan.literals, 7u);  // at(X) for the seven places
  EXPECT_GE(plan.cpu_seconds, 0.0);
}

INSTANTIATE_TEST_SUITE_P(EveryHeuristic, Example7_3Search,
                         ::testing::Values(SearchHeuristic::Add, SearchHeuristic::Max,
                                           SearchHeuristic::Blind));

TEST(SequencePlanner, ComputesEachLiteralsAchieversOncePerSearch) {
  testing::StripsWorld world;
  world.facts = {L("at(s0)")};
  std::map<std::string, int> calls;
  const Domain domain =
      counting(testing::make_strips_domain(world, testing::example_7_3_actions()), calls);
  const SequencePlanner planner(domain);
  const SequencePlan plan = planner.plan({L("at(sg)")});
  ASSERT_TRUE(plan.found) << plan.reason;
  // Every template of the graph achieves `at`, so one instantiation of a literal asks each of
  // the 17 templates once; no literal is asked twice.
  const int templates = static_cast<int>(domain.templates().size());
  for (const auto& [literal, n] : calls)
    EXPECT_EQ(n, templates) << literal;
  EXPECT_EQ(calls.size(), plan.instantiations);
  // at(s0) holds and something deletes it (every move deletes at(*)): it is instantiated too.
  EXPECT_EQ(calls.count("at(s0)"), 1u);

  // A new search starts afresh: the world may have changed in between.
  calls.clear();
  world.facts = {L("at(s3)")};
  const SequencePlan again = planner.plan({L("at(sg)")});
  ASSERT_TRUE(again.found);
  EXPECT_THAT(names(again), ElementsAre("move(s3, sg)"));
  EXPECT_FALSE(calls.empty());
}

// ---- cube and sphere: the order matters ------------------------------------------------------

struct CubeAndSphereSearch : ::testing::Test {
  testing::StripsWorld world;
  Domain domain;
  void SetUp() override {
    world.facts = {L("holding(cube)")};  // the sphere blocks the way: no path_clear(goal)
    domain = testing::make_strips_domain(world, testing::cube_and_sphere_actions());
  }
};

TEST_F(CubeAndSphereSearch, OptimalPlanPutsTheCubeDownBeforePickingTheSphere) {
  const SequencePlan plan =
      SequencePlanner(domain, with(SearchHeuristic::Max)).plan({L("in_region(cube, goal)")});
  ASSERT_TRUE(plan.found) << plan.reason;
  // Seven steps is the optimum: the cube is put down next to the sphere, so after moving the
  // sphere aside the robot is still near the cube (the order PA-BT executes, conflict_test).
  EXPECT_THAT(names(plan),
              ElementsAre("MoveTo(sphere)", "PutDown(cube)", "Pick(sphere)", "MoveAside(sphere)",
                          "Pick(cube)", "MoveTo(goal)", "Place(cube, goal)"));
  EXPECT_DOUBLE_EQ(plan.cost, 7.0);
  EXPECT_EQ(plan.steps[1].purpose.to_string(), "hand_empty");
}

TEST_F(CubeAndSphereSearch, DefaultHeuristicFindsAnOptimalPlanToo) {
  const SequencePlan plan = SequencePlanner(domain).plan({L("in_region(cube, goal)")});
  ASSERT_TRUE(plan.found) << plan.reason;
  EXPECT_DOUBLE_EQ(plan.cost, 7.0);
  const auto n = names(plan);
  const auto at = [&](const std::string& s) {
    return std::find(n.begin(), n.end(), s) - n.begin();
  };
  EXPECT_LT(at("PutDown(cube)"), at("Pick(sphere)"));
  EXPECT_LT(at("MoveAside(sphere)"), at("MoveTo(goal)"));
}

TEST_F(CubeAndSphereSearch, InformedSearchExpandsFewerNodesThanBlind) {
  const std::vector<Condition> goal{L("in_region(cube, goal)")};
  const SequencePlan add = SequencePlanner(domain, with(SearchHeuristic::Add)).plan(goal);
  const SequencePlan blind = SequencePlanner(domain, with(SearchHeuristic::Blind)).plan(goal);
  ASSERT_TRUE(add.found);
  ASSERT_TRUE(blind.found);
  EXPECT_DOUBLE_EQ(blind.cost, 7.0);
  EXPECT_LT(add.expanded_nodes, blind.expanded_nodes);
}

TEST_F(CubeAndSphereSearch, WithTheWayClearNoConflictIsResolved) {
  world.facts = {L("holding(cube)"), L("path_clear(goal)")};
  const SequencePlan plan = SequencePlanner(domain).plan({L("in_region(cube, goal)")});
  ASSERT_TRUE(plan.found);
  EXPECT_THAT(names(plan), ElementsAre("MoveTo(goal)", "Place(cube, goal)"));
}

TEST_F(CubeAndSphereSearch, GoalsThatHoldNeedNoSteps) {
  world.facts = {L("in_region(cube, goal)")};
  const SequencePlan plan = SequencePlanner(domain).plan({L("in_region(cube, goal)")});
  ASSERT_TRUE(plan.found);
  EXPECT_TRUE(plan.steps.empty());
  EXPECT_EQ(plan.expanded_nodes, 0u);
}

TEST_F(CubeAndSphereSearch, TheCompiledPlanReachesTheGoal) {
  const SequencePlan plan = SequencePlanner(domain).plan({L("in_region(cube, goal)")});
  ASSERT_TRUE(plan.found);
  bt::Tree tree([] { return 0.0; });
  tree.set_root(build_plan_tree(tree, domain, plan.steps, "plan"));
  EXPECT_EQ(run_tree(tree), bt::Status::Success);
  EXPECT_EQ(world.done(), names(plan));
  EXPECT_TRUE(world.holds(L("in_region(cube, goal)")));
}

// ---- precondition order ----------------------------------------------------------------------

TEST(SequencePlannerOrder, AnAchieverOfALaterPreconditionNeedsTheEarlierOnes) {
  // Pick lists hand_empty before reachable(obj): the arm reaches for an object only with an
  // empty hand. The effects alone allow MoveTo before PutDown; the order does not.
  testing::StripsWorld world;
  world.facts = {L("holding(cube)")};
  const Domain domain = testing::make_strips_domain(
      world, {{"Pick(obj)",
               "Pick",
               {L("hand_empty"), L("reachable(obj)")},
               {L("holding(obj)")},
               {L("hand_empty")}},
              {"MoveTo(obj)", "MoveTo", {}, {L("reachable(obj)")}, {L("reachable(*)")}},
              {"PutDown(cube)",
               "PutDown",
               {L("holding(cube)")},
               {L("hand_empty")},
               {L("holding(cube)")}}});
  const RelevantActions p = collect_relevant_actions(
      domain, {L("holding(obj)")}, [&](const Literal& l) { return world.holds(l); }, {});
  const auto move = std::find_if(p.actions.begin(), p.actions.end(), [](const GroundAction& a) {
    return a.instance.name == "MoveTo(obj)";
  });
  ASSERT_NE(move, p.actions.end());
  const LiteralId hand_empty = *p.find(L("hand_empty"));
  EXPECT_NE(std::find(move->pre.begin(), move->pre.end(), hand_empty), move->pre.end())
      << "MoveTo(obj) serves Pick's second precondition: it needs the first";

  const SequencePlan plan = SequencePlanner(domain).plan({L("holding(obj)")});
  ASSERT_TRUE(plan.found) << plan.reason;
  EXPECT_THAT(names(plan), ElementsAre("PutDown(cube)", "MoveTo(obj)", "Pick(obj)"));
}

TEST(SequencePlannerOrder, ALiteralNeededFirstSomewhereNeedsNoContext) {
  // reachable(obj) is Pick's second precondition but Look's first: MoveTo gets a copy without
  // context too, and a goal that only needs Look is not held up by hand_empty.
  testing::StripsWorld world;
  world.facts = {L("holding(cube)")};
  const Domain domain = testing::make_strips_domain(
      world, {{"Pick(obj)",
               "Pick",
               {L("hand_empty"), L("reachable(obj)")},
               {L("holding(obj)")},
               {L("hand_empty")}},
              {"Look(obj)", "Look", {L("reachable(obj)")}, {L("seen(obj)")}, {}},
              {"MoveTo(obj)", "MoveTo", {}, {L("reachable(obj)")}, {L("reachable(*)")}}});
  const SequencePlan plan = SequencePlanner(domain).plan({L("seen(obj)")});
  ASSERT_TRUE(plan.found) << plan.reason;
  EXPECT_THAT(names(plan), ElementsAre("MoveTo(obj)", "Look(obj)"));
}

// ---- failures --------------------------------------------------------------------------------

TEST(SequencePlannerFailure, NoTemplateForTheGoal) {
  testing::StripsWorld world;
  const Domain domain = testing::make_strips_domain(world, {}, {L("in_region(cube, shelf)")});
  const SequencePlan plan = SequencePlanner(domain).plan({L("in_region(cube, shelf)")});
  EXPECT_FALSE(plan.found);
  EXPECT_EQ(plan.failed_goal.to_string(), "in_region(cube, shelf)");
  EXPECT_THAT(plan.reason, HasSubstr("no action template achieves 'in_region'"));
  EXPECT_EQ(plan.expanded_nodes, 0u);
}

TEST(SequencePlannerFailure, AMissingPreconditionDeepDownIsExplained) {
  testing::StripsWorld world;
  const Domain domain = testing::make_strips_domain(
      world, {{"a", "A", {L("b")}, {L("goal")}, {}}, {"b", "B", {L("key")}, {L("b")}, {}}});
  const SequencePlan plan = SequencePlanner(domain).plan({L("goal")});
  EXPECT_FALSE(plan.found);
  EXPECT_EQ(plan.failed_goal.to_string(), "goal");
  EXPECT_THAT(plan.reason, HasSubstr("a needs b, and b needs key, and key: no action template "
                                     "achieves 'key'"));
  // What blocks, for the report: the literal at the end of the chain, not the goal.
  ASSERT_TRUE(plan.blocked_at.has_value());
  EXPECT_EQ(plan.blocked_at->to_string(), "key");
  EXPECT_EQ(plan.instantiations, 3u);
}

TEST(SequencePlannerFailure, GoalsThatExcludeEachOtherExhaustTheSearch) {
  testing::StripsWorld world;
  world.facts = {L("holding(cube)"), L("path_clear(goal)")};
  const Domain domain = testing::make_strips_domain(world, testing::cube_and_sphere_actions());
  // Each is reachable on its own; no state has both.
  const SequencePlan plan = SequencePlanner(domain).plan({L("hand_empty"), L("holding(sphere)")});
  EXPECT_FALSE(plan.found);
  EXPECT_EQ(plan.failed_goal.to_string(), "hand_empty");
  EXPECT_THAT(plan.reason, HasSubstr("no order of the relevant actions achieves the goals"));
  EXPECT_GT(plan.expanded_nodes, 1u);
}

TEST(SequencePlannerFailure, EndlessRegressionStopsAtTheExpansionLimit) {
  // Each g_i needs g_{i+1}, forever (templates generated on demand).
  testing::StripsWorld world;
  const Domain domain = testing::endless_regression_domain(world);
  SearchOptions o;
  o.limits.max_instantiations = 25;
  const SequencePlan plan = SequencePlanner(domain, o).plan({L("g(0)")});
  EXPECT_FALSE(plan.found);
  EXPECT_EQ(plan.failed_goal.to_string(), "g(0)");
  EXPECT_THAT(plan.reason, HasSubstr("expansion limit reached (25 literals expanded)"));
  EXPECT_EQ(plan.instantiations, 25u);
}

// ---- budgets ---------------------------------------------------------------------------------

TEST_F(CubeAndSphereSearch, RespectsTheNodeBudget) {
  SearchOptions o;
  o.limits.max_expanded_nodes = 3;
  const SequencePlan plan = SequencePlanner(domain, o).plan({L("in_region(cube, goal)")});
  EXPECT_FALSE(plan.found);
  EXPECT_EQ(plan.failed_goal.to_string(), "in_region(cube, goal)");
  EXPECT_THAT(plan.reason, HasSubstr("node budget (3 nodes expanded)"));
  EXPECT_EQ(plan.expanded_nodes, 3u);
}

TEST_F(CubeAndSphereSearch, RespectsTheTimeBudget) {
  SearchOptions o;
  o.limits.max_cpu_seconds = 0.0;
  const SequencePlan plan = SequencePlanner(domain, o).plan({L("in_region(cube, goal)")});
  EXPECT_FALSE(plan.found);
  EXPECT_THAT(plan.reason, HasSubstr("time budget (0 s of CPU)"));
}

TEST_F(CubeAndSphereSearch, RespectsTheInstantiationBudget) {
  SearchOptions o;
  o.limits.max_instantiations = 2;
  const SequencePlan plan = SequencePlanner(domain, o).plan({L("in_region(cube, goal)")});
  EXPECT_FALSE(plan.found);
  EXPECT_THAT(plan.reason, HasSubstr("expansion limit reached (2 literals expanded)"));
  EXPECT_EQ(plan.instantiations, 2u);
}

// ---- the compiled tree -----------------------------------------------------------------------

struct PlanTree : ::testing::Test {
  testing::StripsWorld world;
  Domain domain;
  bt::Tree tree{[] { return 0.0; }};
  void SetUp() override {
    world.facts = {L("p")};
    // A is done as it starts; B runs for three ticks.
    domain = testing::make_strips_domain(
        world, {{"A", "A", {L("p")}, {L("q")}, {}}, {"B", "B", {L("q")}, {L("r")}, {}, 1.0, 3}});
  }
  void build() {
    const SequencePlan plan = SequencePlanner(domain).plan({L("r")});
    ASSERT_TRUE(plan.found);
    ASSERT_THAT(names(plan), ElementsAre("A", "B"));
    tree.set_root(build_plan_tree(tree, domain, plan.steps, "plan"));
  }
  // Ticks until B runs (A done).
  void start_b() {
    EXPECT_EQ(tree.tick(), bt::Status::Running);  // A starts and is done at once
    EXPECT_EQ(tree.tick(), bt::Status::Running);  // A reported done; B starts
    ASSERT_THAT(world.log, ElementsAre("start A", "done A", "start B"));
  }
};

TEST_F(PlanTree, PreconditionsAreCheckedWhenTheStepStartsOnly) {
  build();
  start_b();
  world.set(L("q"), false);  // B's precondition goes while B runs
  EXPECT_EQ(run_tree(tree), bt::Status::Success);
  EXPECT_THAT(world.done(), ElementsAre("A", "B"));
}

TEST_F(PlanTree, CompletedStepsAreNotCheckedAgain) {
  build();
  start_b();
  world.set(L("p"), false);  // what the completed step A needed: a reactive plan would fail
  EXPECT_EQ(run_tree(tree), bt::Status::Success);
  EXPECT_THAT(world.done(), ElementsAre("A", "B"));
}

TEST_F(PlanTree, AStepWhosePreconditionIsFalseWhenDueBreaksThePlan) {
  build();
  EXPECT_EQ(tree.tick(), bt::Status::Running);  // A starts and is done at once
  world.set(L("q"), false);                     // what B will need, undone by someone else
  EXPECT_EQ(run_tree(tree), bt::Status::Failure);
  EXPECT_THAT(world.log, ElementsAre("start A", "done A"));
}

TEST_F(PlanTree, AnActionIsDoneWhenItsEffectsHold) {
  build();
  start_b();
  world.set(L("r"), true);  // what B is for comes true by itself while B runs
  EXPECT_EQ(run_tree(tree), bt::Status::Success);
  EXPECT_THAT(world.log, ElementsAre("start A", "done A", "start B", "halt B"));
}

TEST_F(PlanTree, AStepWhoseEffectsHoldAlreadyIsSkipped) {
  build();
  world.set(L("q"), true);  // what A is for, before A is due
  EXPECT_EQ(run_tree(tree), bt::Status::Success);
  EXPECT_THAT(world.done(), ElementsAre("B"));
}

TEST_F(PlanTree, AFailingActionBreaksThePlan) {
  world.fail_next["A"] = 1;
  build();
  EXPECT_EQ(run_tree(tree), bt::Status::Failure);
  EXPECT_THAT(world.log, ElementsAre("start A", "fail A"));
}

}  // namespace
}  // namespace pabt::planner
