#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "planner/condition.hpp"
#include "planner/domain.hpp"
#include "planner/literal.hpp"
#include "planner/relaxed_cost.hpp"

namespace pabt::planner {

/// Bounds of one plan search. When one is reached the search fails with a reason naming it,
/// never a hang.
struct SearchLimits {
  /// Literals whose achievers may be computed (each instantiation samples continuous
  /// parameters); the executive passes `PlannerLimits::max_expansions`, the bound PA-BT has on
  /// a whole run.
  std::size_t max_instantiations = 200;
  /// Search nodes expanded (states whose successors were generated).
  std::size_t max_expanded_nodes = 20000;
  /// Thread CPU seconds of the whole search, instantiation and sampling included.
  double max_cpu_seconds = 10.0;
};

struct SearchOptions {
  SearchLimits limits;
  SearchHeuristic heuristic = SearchHeuristic::Add;
  /// f = g + weight × h. 1 is A*; larger trades plan cost for speed.
  double weight = 1.0;
  /// How a literal is evaluated in the world now; empty: through `Domain::bind`. A domain's
  /// closures are pure reads of its state (a condition with memory, such as `battery_ok`'s
  /// hysteresis, keeps it in a monitor the domain updates once per tick), so the plan and the
  /// tree agree without any routing.
  std::function<bool(const Literal&)> holds;
  /// Added to an instance's cost in this search; empty: nothing. (The replanning executive
  /// makes instances that failed before dearer, so that a new plan tries an alternative where
  /// there is one, as PA-BT's fallback does, and the failed one again only where there is
  /// none.)
  std::function<double(const ActionInstance&)> extra_cost;
};

/// One step of a plan: the action instance, and the literal it was found for.
struct PlanStep {
  ActionInstance instance;
  Literal purpose;
};

/// The result of one search: a plan, or why there is none; and what the search did.
struct SequencePlan {
  bool found = false;
  std::vector<PlanStep> steps;  ///< in execution order; empty when the goals hold already
  double cost = 0.0;            ///< the sum of the steps' costs (with `extra_cost`)

  /// Not found: the goal the search names (see `SequencePlanner`; a disjunction's first
  /// alternative).
  Literal failed_goal;
  std::string reason;  ///< not found: why
  /// Not found because nothing achieves this literal from the world now (the end of
  /// `reason`'s chain of needs: `path_clear(cube)` below the goal `in_region(cube, goal_zone)`,
  /// a mover parked on the route): what blocks, for the report; nullopt when the search failed
  /// otherwise.
  std::optional<Literal> blocked_at;

  std::size_t instantiations = 0;  ///< literals whose achievers were computed (each once)
  std::size_t literals = 0;        ///< literals of the ground problem
  std::size_t ground_actions = 0;  ///< relevant action instances
  std::size_t expanded_nodes = 0;
  std::size_t generated_nodes = 0;
  double cpu_seconds = 0.0;

  std::size_t length() const { return steps.size(); }
};

/// A complete-plan search over the same `Domain` PA-BT expands: the replanning baseline's
/// planner (executive/replan_executive.hpp).
///
/// **Ground problem.** From the goals backwards, the achievers of every literal that may be
/// needed are instantiated, each literal at most once per search (relevant_actions.hpp): the
/// same `Domain::achievers` PA-BT calls, with the same HBF-style sampling of continuous
/// parameters from the world as it is now. Literals are evaluated in the world now, once.
///
/// The ground problem reads each instance's precondition order as PA-BT's sequences do: the
/// achiever of a later precondition is used only where the earlier ones hold
/// (relevant_actions.hpp).
///
/// **Search.** A* forward from the world now over the ground problem: a state is the set of
/// literals that hold; an instance applies when its preconditions hold, and leads to the state
/// less the literals its delete patterns match (wildcards resolved; never what it adds) plus
/// its adds; a state is a goal state when every goal holds; g is the sum of the instances'
/// costs; h is h_add by default (relaxed_cost.hpp), or h_max for optimal plans. Ties in f go
/// to the lower h, then to the older node, so that a search is deterministic. Forward search
/// rather than regression because the domain declares no mutual exclusions: a regressed set
/// of subgoals can ask for `hand_empty(arm)` and `holding(arm, cube)` together, and a
/// regression search spends its budget on such sets, whereas every forward state is a state
/// the model can reach.
///
/// **Disjunctions and negations.** A goal or a precondition may be `any_of` several literals,
/// and a literal may be negated. A disjunctive precondition is grounded by splitting the
/// instance, one ground action per choice of alternatives, as PDDL translators ground
/// disjunctive preconditions; a disjunctive goal holds through any alternative
/// (relevant_actions.hpp). So the search picks the cheapest alternative, where PA-BT's
/// Fallback tries them in their order. A negated literal is a literal of its own, made true by
/// a delete of its positive and false by an add (planner/effects.hpp).
///
/// **Failure.** When a goal cannot be reached even with delete effects ignored, that goal is
/// named, with the chain down to a literal nothing achieves and the domain's reason for it;
/// when a bound is reached, or the reachable states are exhausted, the first goal that does
/// not hold now is named with the bound or "no order of the actions achieves the goals".
class SequencePlanner {
 public:
  explicit SequencePlanner(const Domain& domain, SearchOptions options = {});

  /// Searches for a plan that makes every goal hold, from the world now (a disjunctive goal:
  /// any of its alternatives).
  SequencePlan plan(const std::vector<Condition>& goals) const;

  const SearchOptions& options() const { return options_; }

 private:
  const Domain& domain_;
  SearchOptions options_;
};

}  // namespace pabt::planner
