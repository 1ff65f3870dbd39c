// The loader on valid files: every section's values, the defaults, the load options.

#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <cmath>

#include "executive/scenario_loader.hpp"
#include "scenario_test_support.hpp"

namespace pabt::executive {
namespace {

using testing::data_path;
using testing::read_text;
using testing::TempDir;
using testing::test_options;
using Kind = ExpectedFact::Kind;

const std::pair<std::string, std::vector<std::string>>* tags_of(const Scenario& s,
                                                                const std::string& object) {
  for (const auto& entry : s.object_tags) {
    if (entry.first == object) return &entry;
  }
  return nullptr;
}

class CompleteScenario : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = new Scenario(load_scenario(data_path("good/complete.yaml"), test_options()));
  }
  static void TearDownTestSuite() {
    delete scenario_;
    scenario_ = nullptr;
  }
  const Scenario& s() const { return *scenario_; }
  const world::SceneSpec& w() const { return scenario_->world; }

 private:
  static Scenario* scenario_;
};
Scenario* CompleteScenario::scenario_ = nullptr;

TEST_F(CompleteScenario, HeaderAndSeed) {
  EXPECT_EQ(s().name, "kitchen_everything");
  EXPECT_EQ(s().description.rfind("A kitchen with a table", 0), 0u);
  EXPECT_EQ(s().seed, 42u);
  EXPECT_EQ(w().seed, 42u);
  EXPECT_TRUE(s().file.is_absolute());
  EXPECT_EQ(s().file.filename(), "complete.yaml");
  EXPECT_EQ(w().base_dir, s().file.parent_path());
}

TEST_F(CompleteScenario, Robot) {
  const world::RobotSpec& r = w().robot;
  EXPECT_TRUE(r.urdf.is_absolute());
  EXPECT_EQ(r.urdf, (data_path("robots/tiny.urdf")).lexically_normal());
  EXPECT_EQ(r.start, (world::Pose2{0.5, -1.0, 1.5}));
  ASSERT_EQ(r.arm_start.size(), 2u);
  EXPECT_EQ(r.arm_start[0].first, "left");
  EXPECT_EQ(r.arm_start[0].second, (std::vector<double>{0.0, 0.3, -0.6}));
  EXPECT_EQ(r.arm_start[1].first, "right");
  ASSERT_TRUE(r.initially_held.has_value());
  EXPECT_EQ(*r.initially_held, (std::pair<std::string, std::string>{"right", "cup"}));
  EXPECT_EQ(s().robot_mark.line, 10);  // the urdf: value
  EXPECT_EQ(s().robot_mark.column, 9);
}

TEST_F(CompleteScenario, PhysicsFloorBatteryCharger) {
  EXPECT_EQ(w().physics.step_hz, 480.0);
  EXPECT_EQ(w().physics.gravity, Eigen::Vector3d(0, 0, -9.8));
  EXPECT_EQ(w().physics.floor_min, Eigen::Vector2d(-4, -3));
  EXPECT_EQ(w().physics.floor_max, Eigen::Vector2d(6, 5));
  EXPECT_EQ(w().battery.capacity, 80.0);
  EXPECT_EQ(w().battery.initial, 60.0);
  EXPECT_EQ(w().battery.drain_per_metre, 0.5);
  EXPECT_EQ(w().battery.drain_per_radian, 0.02);
  EXPECT_EQ(w().battery.drain_per_second, 0.01);
  EXPECT_EQ(w().battery.charge_per_second, 10.0);
  EXPECT_EQ(s().limits.battery_low, 15.0);
  ASSERT_TRUE(w().charger.has_value());
  EXPECT_EQ(w().charger->name, "dock");
  EXPECT_EQ(w().charger->position, Eigen::Vector2d(-3, 4));
  EXPECT_EQ(w().charger->radius, 0.4);
}

TEST_F(CompleteScenario, Furniture) {
  ASSERT_EQ(w().furniture.size(), 2u);
  const world::FurnitureSpec& table = w().furniture[0];
  EXPECT_EQ(table.name, "table");
  EXPECT_EQ(table.size, Eigen::Vector3d(1.2, 0.8, 0.7));
  EXPECT_EQ(table.position, Eigen::Vector3d(2, 0, 0.35));
  EXPECT_EQ(table.yaw, 0.5);
  EXPECT_FLOAT_EQ(table.color.r, 0.55f);  // brown
  const world::FurnitureSpec& shelf = w().furniture[1];
  EXPECT_FLOAT_EQ(shelf.color.b, 0.35f);
  EXPECT_FLOAT_EQ(shelf.color.a, 0.9f);
  EXPECT_EQ(shelf.yaw, 0.0);  // default
}

TEST_F(CompleteScenario, ObjectsOfEveryShapeWithTags) {
  ASSERT_EQ(w().objects.size(), 4u);
  const world::ObjectSpec& cube = w().objects[0];
  EXPECT_EQ(cube.name, "cube");
  EXPECT_EQ(cube.shape.type, world::ShapeType::Box);
  EXPECT_EQ(cube.shape.size, Eigen::Vector3d(0.05, 0.05, 0.05));
  EXPECT_EQ(cube.position, Eigen::Vector3d(2, 0, 0.725));
  EXPECT_EQ(cube.yaw, 0.1);
  EXPECT_EQ(cube.mass, 0.3);
  EXPECT_EQ(cube.friction, 0.9);
  EXPECT_FLOAT_EQ(cube.color.r, 0.9f);  // red
  const world::ObjectSpec& ball = w().objects[1];
  EXPECT_EQ(ball.shape.type, world::ShapeType::Sphere);
  EXPECT_EQ(ball.shape.radius, 0.04);
  EXPECT_EQ(ball.shape.size, Eigen::Vector3d(0.08, 0.08, 0.08));  // as Shape::sphere keeps it
  const world::ObjectSpec& can = w().objects[2];
  EXPECT_EQ(can.shape.type, world::ShapeType::Cylinder);
  EXPECT_EQ(can.shape.radius, 0.03);
  EXPECT_EQ(can.shape.length, 0.12);
  EXPECT_FLOAT_EQ(can.color.a, 1.0f);
  const world::ObjectSpec& cup = w().objects[3];  // every default
  EXPECT_EQ(cup.shape.type, world::ShapeType::Box);
  EXPECT_EQ(cup.shape.size, world::Shape{}.size);
  EXPECT_EQ(cup.mass, world::ObjectSpec{}.mass);
  EXPECT_EQ(cup.position, world::ObjectSpec{}.position);

  const auto* cube_tags = tags_of(s(), "cube");
  ASSERT_NE(cube_tags, nullptr);
  EXPECT_EQ(cube_tags->second, (std::vector<std::string>{"fruit", "small"}));
  EXPECT_EQ(tags_of(s(), "cup"), nullptr);         // no tags: absent
  const auto* apple_tags = tags_of(s(), "apple");  // added by an event, tagged too
  ASSERT_NE(apple_tags, nullptr);
  EXPECT_EQ(apple_tags->second, (std::vector<std::string>{"fruit"}));
}

TEST_F(CompleteScenario, Regions) {
  ASSERT_EQ(w().regions.size(), 3u);
  EXPECT_EQ(w().regions[0].name, "goal_zone");
  EXPECT_EQ(w().regions[0].min, Eigen::Vector3d(1.7, -0.3, 0.7));
  EXPECT_EQ(w().regions[0].max, Eigen::Vector3d(2.3, 0.3, 1.0));
}

TEST_F(CompleteScenario, Movers) {
  ASSERT_EQ(w().movers.size(), 2u);
  const world::MoverSpec& roomba = w().movers[0];
  EXPECT_EQ(roomba.shape.type, world::ShapeType::Cylinder);
  EXPECT_EQ(roomba.shape.radius, 0.17);
  EXPECT_EQ(roomba.shape.length, 0.09);
  ASSERT_EQ(roomba.waypoints.size(), 3u);
  EXPECT_EQ(roomba.waypoints[2], Eigen::Vector3d(3, -2, 0.045));
  EXPECT_EQ(roomba.speed, 0.25);
  EXPECT_EQ(roomba.mode, world::MoverMode::BackAndForth);
  EXPECT_FALSE(roomba.active);
  EXPECT_EQ(roomba.start_time, 2.0);
  EXPECT_FLOAT_EQ(roomba.color.g, 0.5f);        // grey
  const world::MoverSpec& cat = w().movers[1];  // defaults: the MoverSpec shape
  EXPECT_EQ(cat.shape.type, world::ShapeType::Sphere);
  EXPECT_EQ(cat.shape.radius, 0.15);
  EXPECT_EQ(cat.mode, world::MoverMode::Loop);
  EXPECT_TRUE(cat.active);
  EXPECT_EQ(cat.speed, 0.3);
}

TEST_F(CompleteScenario, EventsOfEveryKind) {
  using K = world::EventSpec::Kind;
  using F = world::FactSpec::Kind;
  const auto& e = w().events;
  ASSERT_EQ(e.size(), 8u);

  EXPECT_EQ(e[0].name, "carry_cube");
  EXPECT_EQ(e[0].kind, K::MoveObject);
  EXPECT_EQ(e[0].at_time, 5.0);
  EXPECT_FALSE(e[0].when.has_value());
  EXPECT_EQ(e[0].target, "cube");
  EXPECT_EQ(e[0].position, Eigen::Vector3d(2.1, 0.1, 0.725));
  EXPECT_EQ(e[0].yaw, 0.2);
  EXPECT_EQ(e[0].duration, 2.0);

  EXPECT_EQ(e[1].kind, K::TeleportObject);
  ASSERT_TRUE(e[1].when.has_value());
  EXPECT_EQ(e[1].when->kind, F::Holding);
  EXPECT_EQ(e[1].when->object, "ball");
  EXPECT_EQ(e[1].when->arm, "left");
  EXPECT_EQ(e[1].delay, 0.5);
  EXPECT_FALSE(e[1].at_time.has_value());

  EXPECT_EQ(e[2].kind, K::TakeHeldObject);
  EXPECT_EQ(e[2].when->kind, F::RobotNear);
  EXPECT_EQ(e[2].when->distance, 0.8);
  EXPECT_EQ(e[2].velocity, Eigen::Vector3d(0, 2, 3));

  EXPECT_EQ(e[3].kind, K::AddObject);
  EXPECT_EQ(e[3].when->kind, F::InRegion);
  EXPECT_EQ(e[3].when->object, "cube");
  EXPECT_EQ(e[3].when->region, "goal_zone");
  EXPECT_EQ(e[3].new_object.name, "apple");
  EXPECT_EQ(e[3].new_object.shape.radius, 0.035);
  EXPECT_EQ(e[3].new_object.mass, 0.15);

  EXPECT_EQ(e[4].kind, K::RemoveObject);
  EXPECT_EQ(e[4].target, "can");
  EXPECT_EQ(e[4].when->kind, F::RobotInRegion);
  EXPECT_EQ(e[4].when->region, "kitchen");

  EXPECT_EQ(e[5].kind, K::StartMover);
  EXPECT_EQ(e[5].target, "roomba");
  EXPECT_EQ(e[5].when->kind, F::MoverAt);
  EXPECT_EQ(e[5].when->object, "cat");
  EXPECT_EQ(e[5].when->value, 1.0);

  EXPECT_EQ(e[6].kind, K::StopMover);
  EXPECT_EQ(e[6].at_time, 30.0);

  EXPECT_EQ(e[7].kind, K::SetBattery);
  EXPECT_EQ(e[7].value, 20.0);
  EXPECT_EQ(e[7].when->kind, F::BatteryBelow);
  EXPECT_EQ(e[7].when->value, 30.0);
}

TEST_F(CompleteScenario, FaultsOfEveryKind) {
  using K = world::FaultSpec::Kind;
  const auto& f = w().faults;
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(f[0].name, "first_grasp_fails");
  EXPECT_EQ(f[0].kind, K::ActionFails);
  EXPECT_EQ(f[0].action, "Pick");
  EXPECT_EQ(f[0].on_attempt, 1);
  EXPECT_FALSE(f[0].probability.has_value());
  EXPECT_EQ(f[1].action, "Place(left, cube, goal_zone)");
  EXPECT_EQ(f[1].probability, 0.25);
  EXPECT_FALSE(f[1].on_attempt.has_value());
  EXPECT_EQ(f[2].kind, K::ArmBreaks);
  EXPECT_EQ(f[2].arm, "left");
  EXPECT_EQ(f[2].at_time, 40.0);
  EXPECT_EQ(f[3].kind, K::Slip);
  EXPECT_EQ(f[3].object, "ball");
  EXPECT_EQ(f[3].after_seconds, 1.5);
  EXPECT_EQ(f[3].count, 2);
}

TEST_F(CompleteScenario, GoalsAndSafety) {
  ASSERT_EQ(s().goals.size(), 2u);
  EXPECT_EQ(s().goals[0].literal.to_string(), "in_region(cube, goal_zone)");
  EXPECT_FALSE(s().goals[0].for_each_tag.has_value());
  EXPECT_EQ(s().goals[0].mark.line, 146);
  EXPECT_EQ(s().goals[0].mark.column, 5);
  EXPECT_EQ(s().goals[1].literal.to_string(), "in_region(_, bin)");
  EXPECT_EQ(s().goals[1].for_each_tag, "fruit");
  ASSERT_EQ(s().safety.size(), 1u);
  EXPECT_EQ(s().safety[0].literal.to_string(), "battery_ok");
}

TEST_F(CompleteScenario, Limits) {
  EXPECT_EQ(s().limits.max_sim_time, 120.0);
  EXPECT_EQ(s().limits.tick_hz, 20.0);
  EXPECT_EQ(s().limits.max_expansions, 50u);
  EXPECT_EQ(s().limits.max_depth, 8u);
  EXPECT_EQ(s().limits.max_tree_nodes, 5000u);
  EXPECT_EQ(s().limits.max_retries_per_action, 2);
}

TEST_F(CompleteScenario, ExpectationsOfEveryKind) {
  ASSERT_TRUE(s().expect.has_value());
  const Expectations& e = *s().expect;
  EXPECT_EQ(e.outcome, Outcome::GoalReached);
  EXPECT_EQ(e.max_sim_time, 100.0);
  EXPECT_EQ(e.min_sim_time, 5.0);
  EXPECT_EQ(e.max_expansions, 40u);
  EXPECT_EQ(e.min_expansions, 2u);
  EXPECT_FALSE(e.unachievable_condition.has_value());
  ASSERT_EQ(e.facts.size(), 10u);
  const std::vector<Kind> kinds = {
      Kind::Halted,           Kind::Started,    Kind::NeverStarted,     Kind::Completed,
      Kind::EventFired,       Kind::FaultFired, Kind::NoExpansionAfter, Kind::FallbackOver,
      Kind::ConflictResolved, Kind::ActionOrder};
  for (std::size_t i = 0; i < kinds.size(); ++i)
    EXPECT_EQ(e.facts[i].kind, kinds[i]) << "fact " << i;
  EXPECT_EQ(e.facts[0].name, "MoveTo(ball)");
  EXPECT_EQ(e.facts[1].name, "Pick(*)");
  EXPECT_EQ(e.facts[4].name, "throw_ball");
  EXPECT_EQ(e.facts[6].name, "wake_roomba");
  EXPECT_EQ(e.facts[7].names, (std::vector<std::string>{"Pick", "Pick"}));
  EXPECT_EQ(e.facts[9].names, (std::vector<std::string>{"Pick", "Place"}));
  EXPECT_EQ(e.mark.line, 161);  // the expect: block's first key
  EXPECT_EQ(e.facts[0].mark.line, 167);
  EXPECT_EQ(e.facts[0].mark.column, 7);
}

TEST_F(CompleteScenario, MarksOfEveryDefinition) {
  std::vector<std::string> names;
  for (const auto& [name, mark] : s().marks)
    names.push_back(name);
  for (const char* expected : {"dock", "table", "cube", "apple", "goal_zone", "roomba",
                               "carry_cube", "first_grasp_fails"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  }
  for (const auto& [name, mark] : s().marks) {
    if (name != "cube") continue;
    EXPECT_EQ(mark.line, 51);  // its name: value
    EXPECT_EQ(mark.column, 11);
    EXPECT_EQ(mark.file, data_path("good/complete.yaml"));
  }
}

TEST(ScenarioLoader, SelfCollisionPairsAndTheirPlaces) {
  TempDir dir("self_collision");
  dir.write("robots/tiny.urdf", read_text(data_path("robots/tiny.urdf")));
  const Scenario s = load_scenario(dir.write("s.yaml", R"(robot:
  urdf: robots/tiny.urdf
  self_collision:
    disable: [[left_link, right_link]]
    enable: [[base, left_link]]
goals: [battery_ok]
)"),
                                   test_options());
  using Pairs = std::vector<std::pair<std::string, std::string>>;
  EXPECT_EQ(s.world.robot.self_collision.disable, (Pairs{{"left_link", "right_link"}}));
  EXPECT_EQ(s.world.robot.self_collision.enable, (Pairs{{"base", "left_link"}}));
  const auto mark = std::find_if(s.robot_marks.begin(), s.robot_marks.end(),
                                 [](const auto& m) { return m.first == "self_collision.base"; });
  ASSERT_NE(mark, s.robot_marks.end());
  EXPECT_EQ(mark->second.line, 5);
  EXPECT_EQ(mark->second.column, 15);
}

TEST(ScenarioDefaults, ApplyToEveryOmittedKey) {
  const Scenario s = load_scenario(data_path("good/minimal.yaml"), test_options());
  EXPECT_EQ(s.name, "minimal");  // the file's stem
  EXPECT_EQ(s.description, "");
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(s.world.seed, 1u);
  EXPECT_EQ(s.world.robot.start, world::Pose2{});
  EXPECT_TRUE(s.world.robot.arm_start.empty());
  EXPECT_FALSE(s.world.robot.initially_held.has_value());
  EXPECT_TRUE(s.world.robot.self_collision.empty());
  const world::PhysicsSpec physics;
  EXPECT_EQ(s.world.physics.step_hz, physics.step_hz);
  EXPECT_EQ(s.world.physics.gravity, physics.gravity);
  EXPECT_EQ(s.world.physics.floor_min, physics.floor_min);
  EXPECT_EQ(s.world.physics.floor_max, physics.floor_max);
  const world::BatterySpec battery;
  EXPECT_EQ(s.world.battery.capacity, battery.capacity);
  EXPECT_EQ(s.world.battery.initial, battery.initial);
  EXPECT_EQ(s.world.battery.drain_per_metre, battery.drain_per_metre);
  EXPECT_EQ(s.world.battery.charge_per_second, battery.charge_per_second);
  EXPECT_FALSE(s.world.charger.has_value());
  EXPECT_TRUE(s.world.objects.empty());
  EXPECT_TRUE(s.world.events.empty());
  const Limits limits;
  EXPECT_EQ(s.limits.max_sim_time, limits.max_sim_time);
  EXPECT_EQ(s.limits.tick_hz, limits.tick_hz);
  EXPECT_EQ(s.limits.max_expansions, limits.max_expansions);
  EXPECT_EQ(s.limits.max_depth, limits.max_depth);
  EXPECT_EQ(s.limits.max_tree_nodes, limits.max_tree_nodes);
  EXPECT_EQ(s.limits.max_retries_per_action, limits.max_retries_per_action);
  EXPECT_EQ(s.limits.battery_low, limits.battery_low);
  EXPECT_TRUE(s.safety.empty());
  EXPECT_FALSE(s.expect.has_value());
  ASSERT_EQ(s.goals.size(), 1u);
  EXPECT_EQ(s.goals[0].literal.predicate, "battery_ok");
}

TEST(ScenarioDefaults, BatteryStartsFullOfItsOwnCapacity) {
  // Only `capacity` is given: `initial` follows it rather than keeping 100.
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() /
      ("pabt_battery_capacity_only_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(file) << "robot: {urdf: " << data_path("robots/tiny.urdf").string()
                      << "}\nbattery: {capacity: 50, low: 10}\ngoals: [battery_ok]\n";
  const Scenario s = load_scenario(file, test_options());
  EXPECT_EQ(s.world.battery.capacity, 50.0);
  EXPECT_EQ(s.world.battery.initial, 50.0);
  std::filesystem::remove(file);
}

TEST(ScenarioExpectations, UnachievableWithACondition) {
  const Scenario s = load_scenario(data_path("good/unachievable.yaml"), test_options());
  ASSERT_TRUE(s.expect.has_value());
  EXPECT_EQ(s.expect->outcome, Outcome::Unachievable);
  ASSERT_TRUE(s.expect->unachievable_condition.has_value());
  EXPECT_EQ(s.expect->unachievable_condition->to_string(), "in_region(*, shelf)");
}

TEST(ScenarioExpectations, AnExecutivesOverridesReplaceTheKeysTheyGive) {
  const Scenario s = load_scenario(data_path("good/expect_per_executive.yaml"), test_options());
  // PA-BT has no overrides here: the block as written.
  const std::optional<Expectations> pabt = s.expect_for("pabt");
  ASSERT_TRUE(pabt.has_value());
  EXPECT_EQ(pabt->outcome, Outcome::Unachievable);
  ASSERT_TRUE(pabt->unachievable_condition.has_value());
  EXPECT_EQ(pabt->max_sim_time, 20.0);
  ASSERT_EQ(pabt->facts.size(), 1u);
  EXPECT_EQ(pabt->facts[0].name, "Pick(*)");

  const std::optional<Expectations> replan = s.expect_for("replan");
  ASSERT_TRUE(replan.has_value());
  EXPECT_EQ(replan->outcome, Outcome::GoalReached);
  // The new outcome drops what was said of the old one; the keys left out are the block's.
  EXPECT_FALSE(replan->unachievable_condition.has_value());
  EXPECT_EQ(replan->max_sim_time, 20.0);
  ASSERT_EQ(replan->facts.size(), 2u);  // the override's list, in place of the block's
  EXPECT_EQ(replan->facts[0].kind, ExpectedFact::Kind::Started);
  EXPECT_EQ(replan->facts[0].name, "MoveTo(*)");
  EXPECT_EQ(replan->facts[1].name, "Push(*)");
  EXPECT_EQ(replan->mark.line, 12);
}

TEST(ScenarioExpectations, WithoutOverridesBothExecutivesReadTheBlock) {
  const Scenario s = load_scenario(data_path("good/unachievable.yaml"), test_options());
  EXPECT_TRUE(s.expect_by_executive.empty());
  ASSERT_TRUE(s.expect_for("replan").has_value());
  EXPECT_EQ(s.expect_for("replan")->outcome, Outcome::Unachievable);
  EXPECT_EQ(s.expect_for("pabt")->unachievable_condition, s.expect->unachievable_condition);
}

TEST(ScenarioOptions, SeedOptionReplacesTheFilesSeed) {
  LoadOptions options = test_options();
  options.seed = 9;
  const Scenario s = load_scenario(data_path("good/complete.yaml"), options);
  EXPECT_EQ(s.seed, 9u);
  EXPECT_EQ(s.world.seed, 9u);
}

TEST(ScenarioOptions, WithoutPredicatesGoalsAreCheckedForSyntaxOnly) {
  // bad/goal_unknown_predicate.yaml fails with the predicates, and loads without them.
  LoadOptions options = test_options();
  EXPECT_THROW(load_scenario(data_path("bad/goal_unknown_predicate.yaml"), options), ScenarioError);
  options.predicates.clear();
  const Scenario s = load_scenario(data_path("bad/goal_unknown_predicate.yaml"), options);
  EXPECT_EQ(s.goals.at(0).literal.predicate, "in_regoin");
  EXPECT_THROW(load_scenario(data_path("bad/goal_syntax.yaml"), options), ScenarioError);
}

TEST(ScenarioOptions, WithoutArmNamesArmsAreNotChecked) {
  LoadOptions options = test_options();
  EXPECT_THROW(load_scenario(data_path("bad/unknown_arm.yaml"), options), ScenarioError);
  options.arm_names = nullptr;
  EXPECT_NO_THROW(load_scenario(data_path("bad/unknown_arm.yaml"), options));
}

TEST(ScenarioOptions, AnUnknownParameterTypeIsTheCallersMistake) {
  LoadOptions options = test_options();
  options.predicates.push_back({"on", {"object", "furniture"}});
  EXPECT_THROW(load_scenario(data_path("good/minimal.yaml"), options), std::invalid_argument);
}

TEST(ScenarioErrors, AMissingFileIsNamedWithoutAPlace) {
  const std::filesystem::path missing = data_path("good/no_such_file.yaml");
  try {
    load_scenario(missing, test_options());
    FAIL() << "expected a ScenarioError";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), missing.string() + ": cannot open scenario file");
    EXPECT_EQ(e.mark().line, 0);
    EXPECT_EQ(e.message(), "cannot open scenario file");
  }
  EXPECT_THROW(load_scenario(data_path("good"), test_options()), ScenarioError);  // a folder
}

TEST(ScenarioErrors, TextIsPathLineColumnMessage) {
  // The path exactly as given (relative here), then 1-based line and column.
  const std::filesystem::path file = data_path("bad/object_negative_mass.yaml");
  try {
    load_scenario(file, test_options());
    FAIL() << "expected a ScenarioError";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ":7:11: mass: must be > 0, got -0.2");
    EXPECT_EQ(e.mark().file, file);
    EXPECT_EQ(e.mark().line, 7);
    EXPECT_EQ(e.mark().column, 11);
    EXPECT_EQ(e.message(), "mass: must be > 0, got -0.2");
  }
}

TEST(ScenarioErrors, SourceMarkPrints) {
  EXPECT_EQ((SourceMark{"a/b.yaml", 3, 7}).to_string(), "a/b.yaml:3:7");
  EXPECT_EQ((SourceMark{"a/b.yaml", 3, 0}).to_string(), "a/b.yaml:3");
  EXPECT_EQ((SourceMark{"a/b.yaml", 0, 0}).to_string(), "a/b.yaml");
  EXPECT_EQ(ScenarioError({"f.yaml", 1, 2}, "two\nlines").what(),
            std::string("f.yaml:1:2: two lines"));
}

}  // namespace
}  // namespace pabt::executive

namespace pabt::executive {
namespace {

TEST(ArmGroups, AGroupAndHeldJointsDeclaredInYamlReachTheRobotModel) {
  const Scenario s =
      load_scenario(testing::data_path("good/arm_group.yaml"), testing::library_options());
  const world::RobotSpec& r = s.world.robot;
  EXPECT_EQ(r.held_joints, (std::map<std::string, double, std::less<>>{{"head_pan_joint", 0.3},
                                                                       {"wheel_left_joint", 4.0}}));
  ASSERT_EQ(r.arm_groups.size(), 1u);
  const world::ArmGroupSpec& g = r.arm_groups[0];
  EXPECT_EQ(g.name, "reacher");
  EXPECT_EQ(g.base_link, "torso_link");
  EXPECT_EQ(g.tip_link, "hand_link");
  EXPECT_EQ(g.tcp_link, "hand_link");
  EXPECT_EQ(g.tcp_xyz, Eigen::Vector3d(0.12, 0.0, 0.01));
  EXPECT_EQ(g.tcp_rpy, Eigen::Vector3d(0.0, 0.1, 0.0));
  EXPECT_EQ(g.approach_axis, "-z");
  EXPECT_EQ(g.gripper_joints, std::vector<std::string>{"left_finger_joint"});
  EXPECT_EQ(g.gripper_open, std::vector<double>{0.06});
  EXPECT_EQ(g.gripper_closed, std::vector<double>{0.03});
  // The world reads the same options: the arm is the group's, the torso held at zero.
  const world::RobotModel robot = world::RobotModel::load(r.urdf, r.options());
  ASSERT_EQ(robot.arms().size(), 1u);
  EXPECT_EQ(robot.arm(0).name, "reacher");
  EXPECT_EQ(robot.arm(0).dof(), 5u);
  // -z approach: the TCP's x axis is the hand frame's -z, turned by the rpy's 0.1 about y.
  const Eigen::Isometry3d tcp = robot.tcp_pose(0, std::vector<double>(5, 0.0), world::Pose2{});
  const std::size_t hand_link = robot.link_index("hand_link");
  std::vector<Eigen::Isometry3d> all;
  robot.fk_all(world::Pose2{}, {std::vector<double>(5, 0.0)}, all);
  const Eigen::Matrix3d in_hand = all[hand_link].linear().transpose() * tcp.linear();
  const Eigen::Vector3d expected =
      Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()) * Eigen::Vector3d(0, 0, -1);
  EXPECT_TRUE(in_hand.col(0).isApprox(expected, 1e-12)) << in_hand.col(0).transpose();
  EXPECT_NEAR(robot.link(robot.link_index("wheel_left")).held_position, 4.0 - 2 * M_PI, 1e-12);
}

}  // namespace
}  // namespace pabt::executive
