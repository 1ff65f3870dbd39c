#pragma once

// A scenario as plain data: the world to build, the goals, the safety conditions, the limits
// and the regression expectations. Filled by the scenario loader (scenario_loader.hpp) from a
// YAML file; every item that later checks may reject keeps the place it came from, so those
// errors can say FILE:LINE:COLUMN too.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "planner/condition.hpp"
#include "planner/literal.hpp"
#include "world/scene_spec.hpp"

namespace pabt::executive {

/// A place in a scenario file (1-based line and column, as editors show them).
struct SourceMark {
  std::filesystem::path file;
  int line = 0;
  int column = 0;
  /// "FILE:LINE:COLUMN"
  std::string to_string() const;
};

/// A goal condition as the domain names it: `in_region(cube, goal_zone)`.
///
/// With `for_each_tag` set, the literal is a template whose `_` arguments stand for every
/// object carrying that tag, present at the start or added later by an event: one goal per
/// such object. (An object of such a goal that is removed from the world counts as done: its
/// subtree is skipped.)
///
/// A goal may be negated (`{not: door_open(kitchen_door)}`: `literal.negated`), or a
/// disjunction (`{any_of: [served(tea), served(coffee)]}`: `any_of`, the book's Remark 7.1).
struct GoalSpec {
  planner::Literal literal;                ///< the goal; of a disjunction, its first alternative
  std::vector<planner::Literal> any_of{};  ///< a disjunction's alternatives; empty: `literal`
  std::optional<std::string> for_each_tag{};
  SourceMark mark{};

  /// The goal as the planner takes it.
  planner::Condition condition() const {
    return any_of.empty() ? planner::Condition(literal) : planner::Condition::either(any_of);
  }
};

/// A condition kept at the highest priority (`battery_ok`): ticked first, expanded like any
/// other condition when it fails, and never passed by a priority increase.
struct SafetySpec {
  planner::Literal literal;
  SourceMark mark;
};

/// `tree: {file: F}`: a subtree written by hand in BehaviorTree.CPP v4 XML (a safety subtree,
/// a starting tree), ticked first, before the safety conditions and the goals; its leaves are
/// the domain's predicates and action templates, bound by ID and ports (planner/xml_subtree.hpp)
/// when the run builds its tree, and the planner grows it like the rest.
struct TreeFileSpec {
  std::filesystem::path file;  ///< absolute
  std::string text;            ///< the file's content, read when the scenario was loaded
  SourceMark mark;             ///< where `file:` is written
};

/// A scheduled change of a domain without a world (`changes:`): at `time` (simulated seconds)
/// the facts `removes` match stop holding and `adds` hold; it fires as the event `name`.
struct FactChange {
  std::string name;
  double time = 0.0;
  std::vector<planner::Literal> adds;
  std::vector<planner::Literal> removes;
  SourceMark mark;
};

/// How a run may end. `Livelock`: the progress monitor saw the robot repeat a cycle of actions
/// without progress, and the planner had nothing left to change (progress_monitor.hpp).
enum class Outcome { GoalReached, Unachievable, TimeLimit, Livelock };

/// Bounds of one run.
struct Limits {
  double max_sim_time = 300.0;  ///< seconds of simulated time
  /// The run goes on at least this long (simulated seconds) even when every goal holds
  /// earlier, so that later events and faults fire; the goals must still hold at the end.
  double min_sim_time = 0.0;
  double tick_hz = 10.0;  ///< control rate: ticks per simulated second
  std::size_t max_expansions = 200;
  std::size_t max_depth = 16;
  std::size_t max_tree_nodes = 20000;
  int max_retries_per_action = 3;
  double battery_low = 20.0;   ///< `battery_ok` holds at or above this level
  double wait_timeout = 30.0;  ///< seconds one attempt of a wait (WaitUntilClear) may take
};

/// One fact about a run that the `expect:` block asserts. Names may use `*` as a wildcard
/// (`Push(*)`).
struct ExpectedFact {
  enum class Kind {
    Halted,            ///< action `name` was halted (stopped while running) at least once
    Started,           ///< action `name` started at least once
    NeverStarted,      ///< action `name` never started
    Completed,         ///< action `name` finished with SUCCESS, or was halted because its goal
                       ///< came true, at least once
    EventFired,        ///< event `name` fired
    FaultFired,        ///< fault `name` fired
    NoExpansionAfter,  ///< no expansion happened after event/fault `name` fired
    FallbackOver,      ///< the final tree has a PPA subtree whose alternatives' actions are of
                       ///< the templates in `names` (in that order)
    ConflictResolved,  ///< at least one conflict was found and resolved
    ActionOrder,       ///< the actions in `names` completed in this relative order
  };
  Kind kind = Kind::Halted;
  std::string name;
  std::vector<std::string> names;
  SourceMark mark;
};

/// The `expect:` block: what a regression run must show.
struct Expectations {
  std::optional<Outcome> outcome;
  std::optional<double> max_sim_time;
  std::optional<double> min_sim_time;
  std::optional<std::size_t> max_expansions;
  std::optional<std::size_t> min_expansions;
  /// For outcome Unachievable: the condition the run must name.
  std::optional<planner::Literal> unachievable_condition;
  /// The run's failure class (failure_class.hpp); may use `*`.
  std::optional<std::string> failure_class;
  /// Bounds on the planner's counts: conflicts found, priority moves made.
  std::optional<std::size_t> min_conflicts, max_conflicts;
  std::optional<std::size_t> min_priority_moves, max_priority_moves;
  /// The first action the run starts (a pattern, `*` allowed).
  std::optional<std::string> first_action;
  /// Bounds on the expansions of the conditions matching a pattern (`path_clear(*)`).
  struct ExpansionsOf {
    std::string condition;
    std::optional<std::size_t> min, max;
    SourceMark mark;
  };
  std::vector<ExpansionsOf> expansions_of;
  std::vector<ExpectedFact> facts;
  SourceMark mark;
};

/// The `domain:` key: which domain runs the file, and the plugin that defines it
/// (docs/scenario-format.md).
struct DomainChoice {
  std::string name;                   ///< the domain's name (DomainBinding::name)
  SourceMark name_mark;               ///< where the name is written
  std::optional<std::string> plugin;  ///< the library, as written (`plugin:`)
  SourceMark plugin_mark;
};

struct Scenario {
  std::filesystem::path file;  ///< the scenario file (absolute)
  /// The file's `domain:` (unset: the file names none, and runs in the domain it was loaded
  /// with, by default the manipulation domain).
  std::optional<DomainChoice> domain;
  std::string name;  ///< defaults to the file's stem
  std::string description;
  std::uint64_t seed = 1;  ///< also `world.seed`; random ranges in the file are drawn from it
  world::SceneSpec world;
  /// A domain without a world (`DomainBinding::has_world` false): the facts that hold at the
  /// start (`facts:`) and the changes scheduled (`changes:`), for the domain to read.
  std::vector<planner::Literal> facts;
  std::vector<FactChange> changes;
  std::vector<GoalSpec> goals;
  std::vector<SafetySpec> safety;
  std::optional<TreeFileSpec> tree;
  Limits limits;
  /// The `expect:` block, as written for a run under either executive.
  std::optional<Expectations> expect;
  /// The block with an executive's overrides (`expect: {..., replan: {...}}`) in place, by the
  /// executive's name ("pabt", "replan"); only those the block overrides keys for.
  std::map<std::string, Expectations, std::less<>> expect_by_executive;

  /// What a run under `executive` ("pabt" or "replan") must show: the block, with that
  /// executive's overrides in place; nullopt when the file has no `expect:`.
  std::optional<Expectations> expect_for(std::string_view executive) const {
    if (const auto it = expect_by_executive.find(executive); it != expect_by_executive.end())
      return it->second;
    return expect;
  }
  /// Tags of each object, by object name (objects without tags are absent).
  std::vector<std::pair<std::string, std::vector<std::string>>> object_tags;
  /// Where each named entity was defined, for errors found after loading (unknown arm, ...).
  std::vector<std::pair<std::string, SourceMark>> marks;
  /// Where the robot's `urdf:` is written. Added for the loader: when no `arm_names` loader
  /// was given, the URDF is first parsed when the world is built, and a URDF it rejects (or an
  /// arm name it lacks) is then reported here, like every other scenario error.
  SourceMark robot_mark;
  /// Where the robot's `start:` ("start") and each `arm_start:` entry ("arm_start.ARM") are
  /// written, and each link a `self_collision:` pair names ("self_collision.LINK"), for the
  /// scene checks run after loading (check_scene).
  std::vector<std::pair<std::string, SourceMark>> robot_marks;
};

/// Leaves out the scenario's disturbances — every event and fault — and keeps all else as the
/// seed drew it (random ranges are drawn in file order whether their value is used or not):
/// the run's undisturbed twin. A run minus its twin is the planning the disturbances cost,
/// apart from the parts of the task that PA-BT would have expanded later anyway.
void remove_disturbances(Scenario& s);

}  // namespace pabt::executive
