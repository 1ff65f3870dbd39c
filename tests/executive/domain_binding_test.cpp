// A user's own symbolic domain through the executive (executive/domain_binding.hpp): the office
// robot of examples/office_executive, loaded against its own predicates and parameter types,
// run by both executives, with a trace, DOT snapshots, a report and its `expect:` block.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "examples/office_executive/office_binding.hpp"
#include "executive/executive.hpp"
#include "executive/expectations.hpp"
#include "executive/manipulation_binding.hpp"
#include "executive/scenario_loader.hpp"
#include "scenario_test_support.hpp"

namespace pabt::executive {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path kCoffee =
    std::filesystem::path(PABT_SOURCE_DIR) / "examples/office_executive/coffee.yaml";

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Scenario load_office(const std::filesystem::path& file) {
  return load_scenario(file, office::office_binding().load_options());
}

RunOptions office_options() {
  RunOptions o;
  o.domain = &office::office_binding();
  return o;
}

// The message of the ScenarioError that loading `text` as an office scenario throws.
std::string office_error(const std::string& text) {
  const testing::TempDir dir("office_error");
  try {
    load_office(dir.write("s.yaml", text));
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(DomainBinding, AScenarioOfADomainWithoutAWorldGivesItsStateAsFacts) {
  const Scenario s = load_office(kCoffee);
  ASSERT_EQ(s.facts.size(), 1u);
  EXPECT_EQ(s.facts[0].to_string(), "robot_at(office)");
  ASSERT_EQ(s.changes.size(), 1u);
  EXPECT_EQ(s.changes[0].name, "door_swings_shut");
  EXPECT_EQ(s.changes[0].time, 4.0);
  EXPECT_EQ(s.changes[0].removes.at(0).to_string(), "door_open(kitchen_door)");
  EXPECT_TRUE(s.world.objects.empty());
}

TEST(DomainBinding, ArgumentsOfTheDomainsOwnTypesAreCheckedAgainstTheirNames) {
  EXPECT_THAT(office_error("goals: [robot_at(kitchn)]\n"),
              HasSubstr("s.yaml:1:18: goals[0]: unknown room 'kitchn' (did you mean 'kitchen'?); "
                        "known: office, corridor, kitchen"));
  EXPECT_THAT(office_error("facts: [served(cake)]\ngoals: [served(coffee)]\n"),
              HasSubstr("s.yaml:1:16: facts[0]: unknown item 'cake'"));
  EXPECT_THAT(office_error("goals: [\"in_region(coffee, office)\"]\n"),
              HasSubstr("unknown predicate 'in_region'"));
}

TEST(DomainBinding, AWorldsSectionsAreErrorsForADomainWithoutOne) {
  EXPECT_THAT(office_error("goals: [served(coffee)]\nobjects: []\n"),
              HasSubstr("s.yaml:2:10: objects: the office domain has no world: 'objects' does not "
                        "apply (its state is given by facts: and changes:)"));
  // ... and facts are an error for the manipulation domain, whose state is the world.
  const testing::TempDir dir("manipulation_facts");
  const auto file = dir.write("m.yaml",
                              "robot: {urdf: r.urdf}\nfacts: [holding(arm, cube)]\n"
                              "goals: [holding(arm, cube)]\n");
  try {
    load_scenario(file, manipulation_binding().load_options());
    ADD_FAILURE() << "facts: loaded for the manipulation domain";
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(), HasSubstr("m.yaml:2:8: facts: the manipulation domain reads its state "
                                    "from the world"));
  }
}

TEST(DomainBinding, ACallerMayNotRedefineASceneType) {
  LoadOptions o = office::office_binding().load_options();
  o.types.push_back({"object", {"cup"}});
  EXPECT_THROW(load_scenario(kCoffee, o), std::invalid_argument);
  o = office::office_binding().load_options();
  o.predicates.push_back({"on_desk", {"desk"}});  // "desk" declared nowhere
  EXPECT_THROW(load_scenario(kCoffee, o), std::invalid_argument);
}

TEST(DomainBinding, TheOfficeRunsThroughTheExecutiveWithTraceDotReportAndExpectations) {
  const testing::TempDir dir("office_run");
  const Scenario s = load_office(kCoffee);
  RunOptions o = office_options();
  o.trace_file = dir.path() / "trace.jsonl";
  o.dot_dir = dir.path() / "dot";
  Executive exec(s, o);
  const RunReport r = exec.run();

  EXPECT_EQ(r.outcome, Outcome::GoalReached) << r.end_cause;
  ASSERT_TRUE(s.expect.has_value());
  EXPECT_THAT(unmet_expectations(*s.expect, r, exec.tree()), ::testing::IsEmpty());
  // The door swung shut under the running GoTo(kitchen): halted, and the door opened again by
  // the subtree already in the tree.
  ASSERT_EQ(r.world_events.size(), 1u);
  EXPECT_EQ(r.world_events[0].name, "door_swings_shut");
  int opened = 0;
  for (const ActionEvent& a : r.actions) {
    if (a.action == "OpenDoor(kitchen_door)" && a.kind == ActionEvent::Kind::Succeeded) ++opened;
  }
  EXPECT_EQ(opened, 2);

  const std::string trace = slurp(o.trace_file);
  EXPECT_THAT(trace, HasSubstr("\"door_swings_shut\""));
  EXPECT_THAT(trace, HasSubstr("\"type\":\"halt\""));
  EXPECT_THAT(trace, HasSubstr("\"GoTo(kitchen)\""));
  EXPECT_THAT(trace, HasSubstr("\"type\":\"end\""));
  ASSERT_GE(r.dot_files.size(), 3u);  // initial, one per expansion, final
  for (const auto& f : r.dot_files)
    EXPECT_THAT(slurp(f), HasSubstr("digraph"));
  const nlohmann::json report = nlohmann::json::parse(to_json(r));
  EXPECT_EQ(report.at("outcome"), "goal_reached");
  EXPECT_EQ(report.at("expansions"), r.expansions());
  EXPECT_EQ(report.at("world_events").size(), 1u);
}

TEST(DomainBinding, AnExpectationTheRunMissesIsReported) {
  Scenario s = load_office(kCoffee);
  s.expect->facts.push_back({ExpectedFact::Kind::NeverStarted, "OpenDoor(*)", {}, {}});
  Executive exec(s, office_options());
  const RunReport r = exec.run();
  EXPECT_THAT(unmet_expectations(*s.expect, r, exec.tree()),
              ::testing::ElementsAre(HasSubstr("OpenDoor(*)")));
}

TEST(DomainBinding, TheTraceOfASymbolicDomainIsByteIdenticalPerSeed) {
  const testing::TempDir dir("office_trace");
  const Scenario s = load_office(kCoffee);
  RunOptions a = office_options(), b = office_options();
  a.trace_file = dir.path() / "a.jsonl";
  b.trace_file = dir.path() / "b.jsonl";
  Executive(s, a).run();
  Executive(s, b).run();
  EXPECT_FALSE(slurp(a.trace_file).empty());
  EXPECT_EQ(slurp(a.trace_file), slurp(b.trace_file));
}

TEST(DomainBinding, TheReplanningBaselineRunsTheSameDomain) {
  Scenario s = load_office(kCoffee);
  RunOptions o = office_options();
  o.executive = ExecutiveKind::Replan;
  const RunReport r = Executive(s, o).run();
  EXPECT_EQ(r.outcome, Outcome::GoalReached) << r.end_cause;
  ASSERT_EQ(r.full_plans, 2u) << "the door that swung shut breaks the first plan";
  EXPECT_THAT(r.plans[1].reason, HasSubstr("door_open(kitchen_door) stopped holding"));
  EXPECT_EQ(r.plans.front().steps,
            (std::vector<std::string>{"GoTo(corridor)", "OpenDoor(kitchen_door)", "GoTo(kitchen)",
                                      "MakeCoffee(coffee)", "GoTo(corridor)", "GoTo(office)",
                                      "Serve(coffee)"}));
}

}  // namespace
}  // namespace pabt::executive
