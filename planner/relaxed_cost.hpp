#pragma once

#include <limits>
#include <vector>

#include "planner/literal_set.hpp"
#include "planner/relevant_actions.hpp"

namespace pabt::planner {

/// The heuristic of the plan search: the cost of reaching the goals from a state when delete
/// effects are ignored (Bonet and Geffner's HSP heuristics). A disjunctive goal costs its
/// cheapest alternative.
enum class SearchHeuristic {
  /// h_add: a literal costs the cheapest achiever's cost plus the *sum* of its preconditions'
  /// costs; the goals cost the sum of theirs. Not admissible (shared subgoals count twice) but
  /// well informed: the default, for satisficing search.
  Add,
  /// h_max: the same with *max* instead of sum. Admissible, so A* with it returns an optimal
  /// plan; weaker, so it expands more nodes.
  Max,
  /// 0 for every state: uniform-cost search (optimal, uninformed). For tests and comparisons.
  Blind,
};

inline constexpr double kUnreachable = std::numeric_limits<double>::infinity();

/// Computes relaxed costs over one ground problem. Keeps its buffers between calls.
class RelaxedCost {
 public:
  RelaxedCost(const RelevantActions& problem, SearchHeuristic heuristic);

  /// The heuristic value of `state` for the problem's goals; `kUnreachable` when some goal
  /// cannot be reached even with delete effects ignored (a dead end).
  double estimate(const LiteralSet& state);
  /// The relaxed cost of every literal from `state` (`kUnreachable` for those out of reach),
  /// by literal id. (With `Blind`, h_max costs: 0 or unreachable would say nothing.)
  const std::vector<double>& literal_costs(const LiteralSet& state);
  /// The relaxed cost of goal `goal` (its cheapest alternative) after the last call.
  double goal_cost(std::size_t goal) const;

 private:
  void propagate(const LiteralSet& state, bool use_sum);

  const RelevantActions& problem_;
  SearchHeuristic heuristic_;
  std::vector<double> cost_;
};

}  // namespace pabt::planner
