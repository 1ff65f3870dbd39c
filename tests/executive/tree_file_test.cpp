// The scenario key `tree:`: a BehaviorTree.CPP XML subtree, its leaves bound to the domain by ID
// and ports, ticked first and grown by the planner; what it gets wrong is one FILE:LINE:COL
// error.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "bt/xml_export.hpp"
#include "executive/executive.hpp"
#include "executive/expectations.hpp"
#include "executive/scenario_loader.hpp"
#include "scenario_test_support.hpp"

namespace pabt::executive {
namespace {

using testing::data_path;
using ::testing::HasSubstr;
using testing::TempDir;

const char* kScenario = R"yaml(robot:
  urdf: %URDF%
  start: {x: 0, y: 0, theta: 0}
floor: {min: [-3, -3], max: [3, 3]}
charger: {name: charger, position: [-2, 2], radius: 0.35}
objects:
  - {name: cube, shape: box, size: [0.05, 0.05, 0.05], position: [1.0, 0.5, 0.025]}
regions:
  - {name: goal_zone, min: [1.5, -2.2, 0.0], max: [2.1, -1.6, 0.3]}
tree: {file: start.xml}
goals: ["in_region(cube, goal_zone)"]
)yaml";

// A scenario in `dir` whose tree file is `xml`; returns the error a run's start gives, or "".
std::string start_error(const TempDir& dir, const std::string& xml) {
  std::string yaml = kScenario;
  yaml.replace(
      yaml.find("%URDF%"), 6,
      (std::filesystem::path(PABT_SOURCE_DIR) / "scenarios/robots/single_arm.urdf").string());
  const auto file = dir.write("s.yaml", yaml);
  dir.write("start.xml", xml);
  try {
    const Scenario s = load_scenario(file, testing::library_options());
    Executive exec(s);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

std::string tree_of(const std::string& body) {
  return "<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"start\">\n" + body +
         "\n  </BehaviorTree>\n</root>\n";
}

TEST(TreeFile, TheHandWrittenSafetySubtreeIsGrownAndTheGoalReached) {
  const Scenario s =
      load_scenario(data_path("tree/hand_written_safety.yaml"), testing::library_options());
  ASSERT_TRUE(s.tree.has_value());
  Executive exec(s);
  // The file's subtree is first under the root, leaves bound to predicates and templates.
  const std::string initial = bt::to_btcpp_xml(exec.tree());
  EXPECT_THAT(initial, HasSubstr("<ReactiveFallback name=\"battery safe\">\n"
                                 "        <battery_ok name=\"battery ok\"/>"));
  EXPECT_THAT(initial, HasSubstr("<robot_at name=\"at the charger\" place=\"charger\"/>"));
  const RunReport r = exec.run();
  EXPECT_EQ(r.outcome, Outcome::GoalReached);
  const std::string final_tree = bt::to_btcpp_xml(exec.tree());
  // The planner grew the author's precondition, and only that: battery_ok, which the file's
  // fallback achieves, was not expanded again.
  EXPECT_THAT(final_tree, HasSubstr("<ReactiveFallback name=\"robot_at(charger)\">"));
  EXPECT_THAT(final_tree, HasSubstr("<GoTo name=\"GoTo(charger)\" place=\"charger\"/>"));
  EXPECT_THAT(final_tree, ::testing::Not(HasSubstr("<ReactiveFallback name=\"battery_ok\">")));
  ASSERT_TRUE(s.expect.has_value());
  EXPECT_EQ(unmet_expectations(*s.expect, r, exec.tree()), std::vector<std::string>{});
}

TEST(TreeFile, UnknownIdsAndPortsAreFileLineColumnErrors) {
  const TempDir dir("tree_file_errors");
  const std::string xml = (dir.path() / "start.xml").string();
  EXPECT_EQ(start_error(dir, tree_of("    <holdin arm=\"arm\" object=\"cube\"/>")),
            xml +
                ":3:6: unknown node ID 'holdin': neither a predicate nor an action template of "
                "the domain, nor a BT.CPP control node or decorator pabt runs");
  EXPECT_EQ(start_error(dir, tree_of("    <holding arm=\"arm\" obj=\"cube\"/>")),
            xml + ":3:24: predicate 'holding' has no port 'obj' (its ports: arm, object)");
  EXPECT_EQ(start_error(dir, tree_of("    <Pick arm=\"arm\"/>")),
            xml + ":3:6: action 'Pick' needs the port 'object'");
  EXPECT_THAT(start_error(dir, tree_of("    <Pick arm=\"arm\" object=\"ghost\"/>")),
              HasSubstr(xml + ":3:6: cannot bind action 'Pick' now: "));
  EXPECT_EQ(start_error(dir, tree_of("    <Action ID=\"holding\" arm=\"arm\" object=\"cube\"/>")),
            xml + ":3:6: 'holding' is a predicate: a Condition, not an Action");
}

TEST(TreeFile, XmlErrorsAreFoundWhenTheScenarioIsLoaded) {
  const TempDir dir("tree_file_load");
  std::string yaml = kScenario;
  yaml.replace(
      yaml.find("%URDF%"), 6,
      (std::filesystem::path(PABT_SOURCE_DIR) / "scenarios/robots/single_arm.urdf").string());
  const auto file = dir.write("s.yaml", yaml);
  dir.write("start.xml", tree_of("    <ReactiveSequence>\n      <holding arm=\"arm\">\n"));
  try {
    load_scenario(file, testing::library_options());
    ADD_FAILURE() << "loaded";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), (dir.path() / "start.xml").string() +
                                         ":6:3: </BehaviorTree> closes <holding> (line 4)");
  }
  std::filesystem::remove(dir.path() / "start.xml");
  try {
    load_scenario(file, testing::library_options());
    ADD_FAILURE() << "loaded";
  } catch (const ScenarioError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("s.yaml:10:"));
    EXPECT_THAT(std::string(e.what()), HasSubstr("tree file 'start.xml' not found"));
  }
}

TEST(TreeFile, TheReplanningBaselineRefusesIt) {
  const Scenario s =
      load_scenario(data_path("tree/hand_written_safety.yaml"), testing::library_options());
  RunOptions o;
  o.executive = ExecutiveKind::Replan;
  EXPECT_THROW(Executive(s, o), ScenarioError);
}

}  // namespace
}  // namespace pabt::executive
