#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bt/node.hpp"
#include "executive/run_session.hpp"
#include "executive/strategy.hpp"
#include "planner/planner_report.hpp"
#include "planner/sequence_planner.hpp"

namespace pabt::executive {

/// The replanning baseline: what users of PlanSys2 or MoveIt Task Constructor do today. Plan a
/// complete sequence, execute it, and when it breaks, plan again from scratch.
///
/// **Planning.** Before the first tick, and whenever the running plan has broken, a complete
/// plan is searched for from the world now (`planner::SequencePlanner`) over the session's
/// domain, with its samplers and motion planner: the same `Domain::achievers` PA-BT expands.
/// The goals are the safety conditions and the goals of the run (for-each goals of the objects
/// that exist). The search's time does not advance the simulation, as PA-BT's refinements do
/// not; its CPU time is the report's planning time.
///
/// **Executing.** The plan is compiled into a new tree (planner/plan_tree.hpp): a
/// `Sequence*` of `Sequence*(preconditions…, action)` steps, not reactive between steps; each
/// step checks its preconditions when it starts. Safety conditions that hold when the plan is
/// made are monitored on every tick, ahead of the plan, as PA-BT's are: root
/// `Sequence(safety…, Sequence*(steps…))`. (Every literal is evaluated through
/// `Domain::bind`: the closures are pure, so `battery_ok`'s hysteresis, kept by the domain's
/// monitor, is the same for the search and the tree.)
///
/// A step's action is done when it succeeds or as soon as its effects hold (an execution
/// monitor's usual test; `WaitUntilClear` is written to be stopped by its goal).
///
/// **Safety first.** While a safety condition does not hold, the plan is for the safety
/// conditions alone (PA-BT ticks nothing else while one fails); once it is done the task is
/// planned for again.
///
/// **Re-planning.** The plan is broken, and a new one is searched for at once (and ticked at
/// the same simulated time), when the root returns FAILURE — an action failed, a step's
/// precondition was false when it was due, a monitored safety condition failed — or when it
/// returns SUCCESS without every goal holding (the world undid a goal, or a goal arrived while
/// it ran). A plan that breaks in the very tick it starts in is replaced at the next control
/// step.
///
/// An action instance that failed costs `kFailurePenalty` more per failure in later searches,
/// so that the next plan tries an alternative where there is one (the side grasp after the
/// top-down one failed, as PA-BT's fallback does) and the same instance again only where
/// there is none; its continuous parameters are sampled afresh either way.
///
/// **Bounds** (the scenario's `limits:` as PA-BT reads them): one search expands at most
/// `max_expansions` literals; when `max_retries_per_action` + 1 plans in a row break before
/// completing a single step, or `max_expansions` plans have been made, the run ends
/// unachievable, naming the goal the failing step served and why; a search that finds no
/// plan ends it too, naming the goal and the search's reason.
class ReplanStrategy final : public Strategy {
 public:
  /// Added to an instance's cost in a search, per earlier failure of that instance.
  static constexpr double kFailurePenalty = 10.0;

  /// Sets an empty `Sequence*` ("no plan yet") as the root until the first plan is made.
  ReplanStrategy(RunSession& run, const ReplanOptions& options);

  void goal_added(const planner::Condition&, const std::optional<std::string>&) override {}
  std::optional<Outcome> before_tick() override;
  bt::Status after_tick(bt::Status status, std::optional<Outcome>& outcome) override;
  std::size_t expansions() const override { return stats_.expansions; }
  void finish(RunReport& report) override;

 private:
  /// Why the plan in the tree stopped, read from the last tick's statuses.
  struct Break {
    std::string reason;
    std::optional<planner::Literal> purpose;  ///< the goal the failing step served
  };

  bool done(bt::Status status);
  Break why_broken(bt::Status status);
  /// Records a broken plan; sets `outcome` when the bounds say the run should end.
  void plan_broke(bt::Status status, std::optional<Outcome>& outcome);
  /// Searches for a plan and puts it in the tree; sets `outcome` when there is none.
  bool replan(std::optional<Outcome>& outcome);
  bt::Node& compile(const planner::SequencePlan& plan, std::size_t number);
  void end_unachievable(const planner::Literal& condition, const std::string& reason,
                        std::optional<Outcome>& outcome);

  RunSession& run_;
  planner::SequencePlanner planner_;
  std::size_t max_plans_;
  int max_breaks_without_progress_;
  std::vector<planner::Literal> safety_;  ///< the scenario's safety conditions

  std::vector<bt::Node*> monitors_;  // of the plan in the tree
  std::vector<bt::Node*> steps_;
  std::vector<planner::Literal> purposes_;        // by step
  std::size_t actions_at_plan_start_ = 0;         // index into the report's action log
  std::optional<std::string> pending_ = "start";  // a plan is due before the next tick: why
  int breaks_without_progress_ = 0;
  bool safety_only_ = false;             // the plan in the tree restores the safety conditions only
  std::map<std::string, int> failures_;  // action instance name → failures so far
  planner::PlannerStats stats_;
};

}  // namespace pabt::executive
