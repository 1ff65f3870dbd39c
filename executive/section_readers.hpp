#pragma once

// One reader per section of a scenario file (docs/scenario-format.md). Each checks its
// section's keys, types and values, defines the names it introduces and registers checks of
// the names it uses with the LoadContext.

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "executive/load_context.hpp"
#include "executive/scenario.hpp"
#include "world/scene_spec.hpp"

namespace pabt::executive {

/// Tags of each object, by object name (Scenario::object_tags).
using ObjectTags = std::vector<std::pair<std::string, std::vector<std::string>>>;

// scene_readers.cpp
/// `robot:`. Resolves the URDF against `base_dir`, checks that it exists and, through
/// `LoadOptions::arm_names`, learns the arms. `urdf_mark` receives the place of `urdf:`.
world::RobotSpec read_robot(LoadContext& ctx, const Item& item,
                            const std::filesystem::path& base_dir, SourceMark& urdf_mark,
                            std::vector<std::pair<std::string, SourceMark>>& robot_marks);
// robot_joint_readers.cpp
/// Places of the `robot.joints` and `robot.arms` entries, by the subject a
/// `world::RobotOptionError` names (`robot.joints.head_pan`, `robot.arms[0].tip_link`).
using OptionMarks = std::vector<std::pair<std::string, SourceMark>>;
/// `robot.joints: {NAME: position}` into `robot.held_joints`.
void read_held_joints(LoadContext& ctx, const Item& item, world::RobotSpec& robot,
                      OptionMarks& marks);
/// `robot.arms: [{name, base_link, tip_link, tcp, approach_axis, gripper}]` into
/// `robot.arm_groups`.
void read_arm_groups(LoadContext& ctx, const Item& item, world::RobotSpec& robot,
                     OptionMarks& marks);
/// The place of `subject`, or of the nearest entry around it the file writes; null if none.
const SourceMark* option_mark(const OptionMarks& marks, std::string subject);

/// `physics:` and `floor:` (either may be absent).
world::PhysicsSpec read_physics(LoadContext& ctx, const std::optional<Item>& physics,
                                const std::optional<Item>& floor);
/// `battery:`; its `low:` goes to `battery_low`.
world::BatterySpec read_battery(LoadContext& ctx, const Item& item, double& battery_low);
world::ChargerSpec read_charger(LoadContext& ctx, const Item& item);
std::vector<world::FurnitureSpec> read_furniture(LoadContext& ctx, const Item& item);
std::vector<world::RegionSpec> read_regions(LoadContext& ctx, const Item& item);

// body_readers.cpp
/// One object: of `objects:`, or of an `add_object:` event (then `added_by` names the event).
world::ObjectSpec read_object(LoadContext& ctx, const Item& item, ObjectTags& tags,
                              const std::string& added_by = {});
std::vector<world::ObjectSpec> read_objects(LoadContext& ctx, const Item& item, ObjectTags& tags);
std::vector<world::MoverSpec> read_movers(LoadContext& ctx, const Item& item);

// event_reader.cpp
/// `events:`. `battery_capacity` bounds `set_battery`.
std::vector<world::EventSpec> read_events(LoadContext& ctx, const Item& item,
                                          double battery_capacity, ObjectTags& tags);

// fault_reader.cpp
std::vector<world::FaultSpec> read_faults(LoadContext& ctx, const Item& item);

// domain_choice_reader.cpp
/// `domain:`: `NAME` or `{name: NAME, plugin: LIBRARY}`.
DomainChoice read_domain_choice(const YamlReader& yaml, const Item& item);

// goal_readers.cpp
/// `goals:`: at least one.
std::vector<GoalSpec> read_goals(LoadContext& ctx, const Item& item);
/// `facts:` and `changes:` of a domain without a world (fact_readers.cpp).
std::vector<planner::Literal> read_facts(LoadContext& ctx, const Item& item);
std::vector<FactChange> read_changes(LoadContext& ctx, const Item& item);
std::vector<SafetySpec> read_safety(LoadContext& ctx, const Item& item);
/// `limits:` into `limits` (whose `battery_low` it leaves alone).
void read_limits(LoadContext& ctx, const Item& item, Limits& limits);
/// Refuses rates whose physics steps per control tick are not 1..kMaxStepsPerTick, at
/// `limits.tick_hz` (or `physics.step_hz` when only that is given).
void check_steps_per_tick(LoadContext& ctx, const Scenario& s, const std::optional<Item>& physics,
                          const std::optional<Item>& limits);

// tree_file.cpp
/// `tree:`: reads the file it names and checks its XML and its control nodes (the leaves are
/// checked against the domain when the run builds its tree).
TreeFileSpec read_tree_file(LoadContext& ctx, const Item& item,
                            const std::filesystem::path& base_dir);

// expect_reader.cpp
/// The `expect:` block; its `pabt:` and `replan:` overrides, each applied to a copy of the
/// block, go into `by_executive` under the executive's name.
Expectations read_expect(LoadContext& ctx, const Item& item,
                         std::map<std::string, Expectations, std::less<>>& by_executive);

}  // namespace pabt::executive
