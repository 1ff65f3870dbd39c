#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "executive/progress_monitor.hpp"
#include "executive/scenario.hpp"
#include "planner/manipulation/motion_stats.hpp"
#include "planner/planner_report.hpp"
#include "world/reports.hpp"

namespace pabt::executive {

std::string_view to_string(Outcome o);

/// An action's life as the run saw it.
struct ActionEvent {
  enum class Kind { Started, Succeeded, Failed, Halted };
  double time = 0.0;
  Kind kind = Kind::Started;
  std::string action;  ///< instance name: "Pick(arm, cube)"
  std::string type;    ///< template: "Pick"
  std::string reason;  ///< Failed: why; Halted: "goal achieved" or "preempted"
  /// Halted because the condition it works for came true (the PPA subtree above it
  /// succeeded): the action did its job, or the world did it; expectations count it as
  /// completed.
  bool goal_achieved = false;
};
std::string_view to_string(ActionEvent::Kind k);

/// One call of the planner's `refine()`, with the time it happened at.
struct RefinementRecord {
  double time = 0.0;
  planner::RefineResult result;
};

/// One plan search of the replanning baseline (replan_strategy.hpp), with the time it ran at.
struct PlanRecord {
  double time = 0.0;
  std::string reason;  ///< why it planned: "start", "step 3 failed: …", "safety: …"
  bool found = false;
  std::vector<std::string> steps;  ///< action instance names, in execution order
  double cost = 0.0;
  planner::Literal failed_goal;  ///< not found: the goal named, and why
  std::string failure;
  std::size_t instantiations = 0;  ///< literals whose achievers were computed
  std::size_t expanded_nodes = 0;
  std::size_t generated_nodes = 0;
  double cpu_seconds = 0.0;  ///< the whole search, sampling and motion queries included
};

using planner::operator+=;  // found by argument-dependent lookup for `PlanningCost`
using planner::operator-;

/// Planning done by one party (planning_ledger.hpp): its CPU time and its geometric queries
/// (`PlanningWork`), which, unlike CPU time, a run of the same seed repeats exactly.
struct PlanningCost {
  double cpu_seconds = 0.0;
  planner::manipulation::PlanningWork work;

  /// `+=` and `-` field by field (planner/tally.hpp).
  static constexpr auto fields() {
    return std::tuple{&PlanningCost::cpu_seconds, &PlanningCost::work};
  }
  bool operator==(const PlanningCost&) const = default;
};

/// The planning one control step spent, at the simulated time of the step: the planner's calls
/// (refinements or plan searches, their sampling and motion queries included) and the motion
/// queries of the actions the step started (routes and arm paths, the same for every
/// executive).
struct PlanningStep {
  double time = 0.0;
  PlanningCost planner_calls;
  PlanningCost action_starts;
};

/// What one run did: the outcome, the counts of the summary, and the logs the expectations
/// and the batch tools read.
struct RunReport {
  std::string scenario;
  std::filesystem::path file;
  std::uint64_t seed = 0;
  Outcome outcome = Outcome::TimeLimit;
  std::optional<planner::Literal> unachievable_condition;
  std::string unachievable_reason;
  /// For a run that missed its goal: its failure class (failure_class.hpp) and one sentence
  /// on why it ended (the condition, the cycle, or what went on at the time limit).
  std::string failure_class;
  std::string end_cause;
  /// Outcome Livelock: the cycle that ended the run.
  std::optional<CycleReport> livelock;
  /// Cycles the planner answered by re-ordering the tree (the run went on).
  std::vector<CycleReport> cycles_resolved;

  double sim_time = 0.0;
  double wall_seconds = 0.0;
  std::uint64_t ticks = 0;
  std::size_t halts = 0;
  std::size_t tree_nodes = 0;
  std::string executive = "pabt";  ///< "pabt" or "replan"
  /// Complete plans computed (the replanning baseline); 0 for PA-BT, which never plans a
  /// complete sequence.
  std::size_t full_plans = 0;
  /// Every plan search of the baseline, found or not (empty for PA-BT). For the baseline,
  /// `planner.expansions` counts the literals the searches expanded (computed achievers for),
  /// PA-BT's unit of planning work, and `planner.cpu_seconds` their CPU time.
  std::vector<PlanRecord> plans;
  planner::PlannerStats planner;
  planner::manipulation::MotionStats motion;
  /// The run's planning (planning_ledger.hpp), by who did it: the planner's calls, timed
  /// around each call, and the motion queries actions made as they started.
  PlanningCost planner_calls;
  PlanningCost action_starts;
  /// The same, step by step (only the steps that planned), so that the planning done after a
  /// disturbance can be told from the planning done before it.
  std::vector<PlanningStep> planning_steps;

  std::vector<ActionEvent> actions;
  std::vector<RefinementRecord> refinements;
  std::vector<world::Report> world_events;  ///< events and faults that fired
  std::vector<std::filesystem::path> dot_files;

  std::size_t expansions() const { return planner.expansions; }
  std::size_t motion_plans() const { return motion.base_plans + motion.arm_plans; }
  /// All planning: the planner's calls and the actions' motion queries as they started.
  PlanningCost all_planning() const {
    PlanningCost all = planner_calls;
    return all += action_starts;
  }
};

/// The report as one JSON document (for `--report` and batch results; docs/report-format.md,
/// docs/report.schema.json), and back. `report_from_json` throws std::runtime_error naming
/// the field when a field the format always has is missing or has the wrong type. Fields the
/// document does not hold read as their defaults: `ActionEvent::type`, `PlannerStats`'
/// `duplicate_expansions` and `cpu_seconds`, an expansion's tree positions and moves.
std::string to_json(const RunReport& report);
RunReport report_from_json(std::string_view json);

}  // namespace pabt::executive
