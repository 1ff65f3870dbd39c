// Disjunctive and negated conditions (the book's Remark 7.1) in the PA-BT core, on a symbolic
// office: a goal or a precondition may hold through any of several literals (a Fallback of
// conditions, each grown into its own PPA subtree when it fails), and a literal may be negated
// (`not door_open(door)`: achieved by an action that deletes `door_open(door)`, undone by one
// that adds it).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>

#include "bt/xml_export.hpp"
#include "planner/condition.hpp"
#include "planner/effects.hpp"
#include "planner/pabt_planner.hpp"
#include "planner/plan_tree.hpp"
#include "planner/sequence_planner.hpp"
#include "planner/xml_subtree.hpp"
#include "strips_world.hpp"

namespace pabt::planner {
namespace {

using ::testing::ElementsAre;
using testing::L;

Literal negated(const std::string& text) {
  Literal l = L(text);
  l.negated = true;
  return l;
}

// The robot serves a drink: tea from the kitchen's kettle when `kettle_ok`, coffee from the
// machine when `machine_ok`; it needs no other preconditions, so the tests see only the
// choices the planner makes.
struct Office {
  testing::StripsWorld world;
  Domain domain;

  explicit Office(std::set<Literal> facts) {
    world.facts = std::move(facts);
    auto reads = [this](const Literal& l) { return [this, l] { return world.holds(l); }; };
    for (const char* p : {"served", "kettle_ok", "machine_ok", "door_open", "alarm_on", "inside",
                          "has_key", "door_unlocked"}) {
      domain.add_predicate({p, {}, reads, ""});
    }
    domain.add_predicate({"served", {"symbol"}, reads, ""});
    add("Brew", {}, {L("kettle_ok")}, {L("served(tea)")}, {}, {"served"},
        [](const Literal& g) { return g == L("served(tea)"); });
    add("MakeCoffee", {}, {L("machine_ok")}, {L("served(coffee)")}, {}, {"served"},
        [](const Literal& g) { return g == L("served(coffee)"); });
    // Closing the door achieves `not door_open`; opening it undoes it.
    add("CloseDoor", {}, {}, {}, {L("door_open")}, {"not door_open"},
        [](const Literal& g) { return g == negated("door_open"); });
    add("Disarm", {}, {}, {}, {L("alarm_on")}, {"not alarm_on"},
        [](const Literal& g) { return g == negated("alarm_on"); });
    add("Enter", {}, {negated("alarm_on")}, {L("inside")}, {}, {"inside"},
        [](const Literal& g) { return g == L("inside"); });
  }

  void add(const std::string& name, std::vector<Condition> any_of_pre, std::vector<Literal> pre,
           std::vector<Literal> adds, std::vector<Literal> deletes,
           std::vector<std::string> achieves, std::function<bool(const Literal&)> offers) {
    const testing::GroundAction a{name, name, pre, adds, deletes};
    domain.add_template(
        {.name = name,
         .achieves = achieves,
         .instantiate = [this, a, any_of_pre, offers](const Literal& goal) -> Instances {
           if (!offers(goal)) return Instances::none("not this one");
           ActionInstance inst = testing::strips_instance(world, a);
           inst.any_of_preconditions = any_of_pre;
           return std::vector{std::move(inst)};
         }});
  }
};

// Ticks and refines as the executive does, until SUCCESS or an unachievable answer.
std::optional<RefineResult> run(bt::Tree& tree, PabtPlanner& planner, int max_ticks = 30) {
  for (int i = 0; i < max_ticks; ++i) {
    if (tree.tick() != bt::Status::Failure) {
      if (tree.root()->status() == bt::Status::Success) return std::nullopt;
      continue;
    }
    RefineResult r = planner.refine();
    if (r.kind == RefineResult::Kind::Unachievable) return r;
  }
  ADD_FAILURE() << "no end after " << max_ticks << " ticks";
  return std::nullopt;
}

TEST(AnyOf, ExpandsTheFirstAlternativeThatCanBeAchieved) {
  Office office({L("machine_ok")});  // the kettle is broken: no tea
  // Brew needs kettle_ok, which nothing achieves; MakeCoffee needs machine_ok, which holds.
  bt::Tree tree([] { return 0.0; });
  PabtPlanner planner(tree, office.domain);
  planner.initialize(
      std::vector<Condition>{Condition::either({L("served(tea)"), L("served(coffee)")})});
  EXPECT_FALSE(run(tree, planner).has_value());
  EXPECT_THAT(office.world.done(), ElementsAre("MakeCoffee"));
  // The goal is a Fallback of its alternatives, each expanded in place into its PPA subtree.
  const bt::Node& goal = *tree.root()->children().back();
  EXPECT_EQ(goal.kind(), bt::NodeKind::Fallback);
  EXPECT_EQ(goal.name(), "any_of(served(tea), served(coffee))");
  ASSERT_EQ(goal.children().size(), 2u);
  EXPECT_EQ(goal.children()[0]->kind(), bt::NodeKind::PpaFallback);  // tried first: Brew
  EXPECT_EQ(goal.children()[1]->kind(), bt::NodeKind::PpaFallback);
  std::vector<std::string> expanded;
  for (const Literal& l : planner.expanded())
    expanded.push_back(l.to_string());
  EXPECT_THAT(expanded, ElementsAre("served(tea)", "served(coffee)"));
}

TEST(AnyOf, TakesTheFirstAlternativeWhenBothCanBeAchieved) {
  Office office({L("machine_ok"), L("kettle_ok")});
  bt::Tree tree([] { return 0.0; });
  PabtPlanner planner(tree, office.domain);
  planner.initialize(
      std::vector<Condition>{Condition::either({L("served(tea)"), L("served(coffee)")})});
  EXPECT_FALSE(run(tree, planner).has_value());
  EXPECT_THAT(office.world.done(), ElementsAre("Brew"));
  EXPECT_EQ(planner.stats().expansions, 1u);
}

TEST(AnyOf, HoldsThroughAnyAlternativeWithoutPlanning) {
  Office office({L("served(coffee)")});
  bt::Tree tree([] { return 0.0; });
  PabtPlanner planner(tree, office.domain);
  planner.initialize(
      std::vector<Condition>{Condition::either({L("served(tea)"), L("served(coffee)")})});
  EXPECT_EQ(tree.tick(), bt::Status::Success);
  EXPECT_EQ(planner.stats().expansions, 0u);
  EXPECT_TRUE(
      bind_condition(office.domain, Condition::either({L("served(tea)"), L("served(coffee)")}))());
}

TEST(AnyOf, UnachievableWhenNoAlternativeCanBeAchieved) {
  Office office({});  // neither the kettle nor the machine works
  bt::Tree tree([] { return 0.0; });
  PabtPlanner planner(tree, office.domain);
  planner.initialize(
      std::vector<Condition>{Condition::either({L("served(tea)"), L("served(coffee)")})});
  const auto r = run(tree, planner);
  ASSERT_TRUE(r.has_value());
  EXPECT_TRUE(office.world.done().empty());
}

TEST(AnyOf, APreconditionHoldsThroughAnyAlternative) {
  // Entering needs the key or the door unlocked, after `not alarm_on`; the door is unlocked.
  Office office({L("door_unlocked")});
  office.add("Walk", {Condition::either({L("has_key"), L("door_unlocked")})}, {}, {L("inside")}, {},
             {"inside"}, [](const Literal& g) { return g == L("inside"); });
  bt::Tree tree([] { return 0.0; });
  PabtPlanner planner(tree, office.domain);
  planner.initialize({L("inside")});
  office.world.facts.insert(L("alarm_on"));  // Enter (first, cheaper by order) needs Disarm
  EXPECT_FALSE(run(tree, planner).has_value());
  EXPECT_TRUE(office.world.holds(L("inside")));
  // inside's PPA: Sequence(not alarm_on, Enter) and Sequence(any_of(has_key, door_unlocked),
  // Walk); the disjunctive precondition is a Fallback in the sequence.
  const bt::Node& ppa = *tree.root()->children().back();
  ASSERT_EQ(ppa.kind(), bt::NodeKind::PpaFallback);
  ASSERT_EQ(ppa.children().size(), 3u);
  const bt::Node& walk = *ppa.children()[2];
  ASSERT_EQ(walk.children().size(), 2u);
  EXPECT_EQ(walk.children()[0]->kind(), bt::NodeKind::Fallback);
  EXPECT_EQ(walk.children()[0]->name(), "any_of(has_key, door_unlocked)");
}

TEST(Not, IsAchievedByAnActionThatDeletesTheLiteral) {
  Office office({L("door_open")});
  bt::Tree tree([] { return 0.0; });
  PabtPlanner planner(tree, office.domain);
  planner.initialize({negated("door_open")});
  EXPECT_FALSE(run(tree, planner).has_value());
  EXPECT_THAT(office.world.done(), ElementsAre("CloseDoor"));
  EXPECT_FALSE(office.world.holds(L("door_open")));
  ASSERT_EQ(planner.expanded().size(), 1u);
  EXPECT_EQ(planner.expanded()[0].to_string(), "not door_open");
}

TEST(Not, ANegatedPreconditionIsExpandedLikeAnyOther) {
  Office office({L("alarm_on")});
  bt::Tree tree([] { return 0.0; });
  PabtPlanner planner(tree, office.domain);
  planner.initialize({L("inside")});
  EXPECT_FALSE(run(tree, planner).has_value());
  EXPECT_THAT(office.world.done(), ElementsAre("Disarm", "Enter"));
}

TEST(Not, TheBaselinePlansForANegatedGoal) {
  Office office({L("door_open"), L("alarm_on")});
  const SequencePlanner planner(office.domain);
  const SequencePlan plan = planner.plan({L("inside"), negated("door_open")});
  ASSERT_TRUE(plan.found) << plan.reason;
  std::vector<std::string> steps;
  for (const PlanStep& s : plan.steps)
    steps.push_back(s.instance.name);
  EXPECT_THAT(steps, ::testing::UnorderedElementsAre("Disarm", "Enter", "CloseDoor"));
}

std::vector<std::string> step_names(const SequencePlan& plan) {
  std::vector<std::string> out;
  for (const PlanStep& s : plan.steps)
    out.push_back(s.instance.name);
  return out;
}

TEST(AnyOf, TheBaselinePlansForTheAlternativeThatCanBeReached) {
  Office office({L("machine_ok")});  // no tea: the kettle is broken
  const SequencePlanner planner(office.domain);
  const SequencePlan plan =
      planner.plan({Condition::either({L("served(tea)"), L("served(coffee)")})});
  ASSERT_TRUE(plan.found) << plan.reason;
  EXPECT_THAT(step_names(plan), ElementsAre("MakeCoffee"));
}

TEST(AnyOf, TheBaselineNeedsNoPlanWhenAnAlternativeHolds) {
  Office office({L("served(coffee)")});
  const SequencePlan plan = SequencePlanner(office.domain)
                                .plan({Condition::either({L("served(tea)"), L("served(coffee)")})});
  ASSERT_TRUE(plan.found) << plan.reason;
  EXPECT_TRUE(plan.steps.empty());
  // Kept through the coffee: the tea is not needed, and its achievers are not computed (PA-BT's
  // Fallback does not expand it either).
  EXPECT_EQ(plan.instantiations, 0u);
}

TEST(AnyOf, TheBaselineNamesEveryAlternativeWhenNoneCanBeReached) {
  Office office({});
  const SequencePlan plan = SequencePlanner(office.domain)
                                .plan({Condition::either({L("served(tea)"), L("served(coffee)")})});
  ASSERT_FALSE(plan.found);
  EXPECT_EQ(plan.failed_goal, L("served(tea)"));
  EXPECT_THAT(plan.reason, ::testing::HasSubstr("any_of(served(tea), served(coffee))"));
  EXPECT_THAT(plan.reason, ::testing::HasSubstr("served(tea): Brew needs kettle_ok"));
  EXPECT_THAT(plan.reason, ::testing::HasSubstr("served(coffee): MakeCoffee needs machine_ok"));
  ASSERT_TRUE(plan.blocked_at.has_value());
  EXPECT_EQ(*plan.blocked_at, L("kettle_ok"));
}

// Walking in needs the key or the door unlocked; the door is locked, and the key is on its
// hook. The baseline grounds Walk once per alternative, as PDDL translators split a
// disjunctive precondition, and plans TakeKey first.
struct KeyOffice : Office {
  KeyOffice() : Office({}) {
    domain.add_predicate({"arrived",
                          {},
                          [this](const Literal& l) { return [this, l] { return world.holds(l); }; },
                          ""});
    add("TakeKey", {}, {}, {L("has_key")}, {}, {"has_key"},
        [](const Literal& g) { return g == L("has_key"); });
    add("Walk", {Condition::either({L("has_key"), L("door_unlocked")})}, {}, {L("arrived")}, {},
        {"arrived"}, [](const Literal& g) { return g == L("arrived"); });
  }
};

TEST(AnyOf, TheBaselineAchievesAnAlternativeOfADisjunctivePrecondition) {
  KeyOffice office;
  const SequencePlan plan = SequencePlanner(office.domain).plan({L("arrived")});
  ASSERT_TRUE(plan.found) << plan.reason;
  EXPECT_THAT(step_names(plan), ElementsAre("TakeKey", "Walk"));
}

TEST(AnyOf, TheBaselineUsesAnAlternativeOfADisjunctivePreconditionThatHolds) {
  KeyOffice office;
  office.world.facts.insert(L("door_unlocked"));
  const SequencePlan plan = SequencePlanner(office.domain).plan({L("arrived")});
  ASSERT_TRUE(plan.found) << plan.reason;
  EXPECT_THAT(step_names(plan), ElementsAre("Walk"));
}

TEST(AnyOf, TheBaselinesPlanTreeChecksADisjunctivePreconditionAsAFallback) {
  KeyOffice office;
  office.world.facts.insert(L("door_unlocked"));
  const SequencePlan plan = SequencePlanner(office.domain).plan({L("arrived")});
  ASSERT_TRUE(plan.found) << plan.reason;
  bt::Tree tree([] { return 0.0; });
  auto& root = build_plan_tree(tree, office.domain, plan.steps, "plan");
  tree.set_root(root);
  ASSERT_EQ(root.child_count(), 1u);
  const bt::Node& step = root.child(0);
  ASSERT_EQ(step.children().size(), 2u);  // the precondition, then the action's done-monitor
  EXPECT_EQ(step.children()[0]->kind(), bt::NodeKind::Fallback);
  EXPECT_EQ(step.children()[0]->name(), "any_of(has_key, door_unlocked)");
  bt::Status s = bt::Status::Running;
  for (int i = 0; i < 5 && s == bt::Status::Running; ++i)
    s = tree.tick();  // an action's start takes effect after the tick that reached it
  EXPECT_EQ(s, bt::Status::Success);
  EXPECT_TRUE(office.world.holds(L("arrived")));
}

TEST(AnyOf, TheBaselineKeepsADisjunctiveGoalWithANegatedOne) {
  // The tea or the coffee, and the door left shut, which brewing coffee does not touch.
  Office office({L("machine_ok"), L("door_open")});
  const SequencePlan plan =
      SequencePlanner(office.domain)
          .plan({Condition::either({L("served(tea)"), L("served(coffee)")}), negated("door_open")});
  ASSERT_TRUE(plan.found) << plan.reason;
  EXPECT_THAT(step_names(plan), ::testing::UnorderedElementsAre("MakeCoffee", "CloseDoor"));
}

TEST(Not, ExportsToBtcppXmlAsAnInvertedPredicateAndReadsBackNegated) {
  Office office({L("door_open")});
  bt::Tree tree([] { return 0.0; });
  PabtPlanner planner(tree, office.domain);
  planner.initialize({negated("door_open")});
  const std::string xml = bt::to_btcpp_xml(tree);
  EXPECT_THAT(xml, ::testing::HasSubstr("<Inverter name=\"not door_open\">"));
  EXPECT_THAT(xml, ::testing::HasSubstr("<door_open name=\"door_open\"/>"));
  EXPECT_THAT(xml, ::testing::Not(::testing::HasSubstr("not_door_open")));

  bt::Tree copy([] { return 0.0; });
  std::vector<const LiteralCondition*> made;
  copy.set_root(read_xml_subtree(
      copy, office.domain, xml, [&](const Literal& l, std::string_view name) -> LiteralCondition& {
        auto& c = copy.adopt(std::make_unique<LiteralCondition>(l, office.domain.bind(l)), name);
        copy.set_model(c, office.domain.condition_model(l));
        made.push_back(&c);
        return c;
      }));
  ASSERT_EQ(made.size(), 1u);
  EXPECT_EQ(made[0]->literal(), negated("door_open"));
  EXPECT_EQ(made[0]->name(), "not door_open");
  EXPECT_EQ(made[0]->parent(), copy.root());    // no Inverter left between them
  EXPECT_EQ(copy.tick(), bt::Status::Failure);  // the door is open
  EXPECT_EQ(bt::to_btcpp_xml(copy), xml);
}

TEST(Effects, ANegatedLiteralIsMadeTrueByADeleteAndFalseByAnAdd) {
  const Literal open = L("door_open(d)");
  Literal closed = open;
  closed.negated = true;
  EXPECT_TRUE(makes_true({}, {L("door_open(*)")}, closed));
  EXPECT_FALSE(makes_true({open}, {L("door_open(*)")}, closed));  // re-added: still open
  EXPECT_TRUE(makes_false({open}, {}, closed));
  EXPECT_FALSE(makes_false({}, {L("door_open(*)")}, closed));
  EXPECT_TRUE(makes_true({open}, {}, open));
  EXPECT_TRUE(makes_false({}, {L("door_open(*)")}, open));
}

TEST(Literal, ANegatedLiteralNamesItsNegation) {
  Literal l = L("door_open(kitchen_door)");
  EXPECT_EQ(l.to_string(), "door_open(kitchen_door)");
  l.negated = true;
  EXPECT_EQ(l.to_string(), "not door_open(kitchen_door)");
  EXPECT_NE(l, L("door_open(kitchen_door)"));
  EXPECT_EQ(l.positive(), L("door_open(kitchen_door)"));
  // A pattern matches a literal of its own sign only.
  EXPECT_FALSE(l.matched_by(L("door_open(*)")));
  Literal pattern = L("door_open(*)");
  pattern.negated = true;
  EXPECT_TRUE(l.matched_by(pattern));
}

}  // namespace
}  // namespace pabt::planner
