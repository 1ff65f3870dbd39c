#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "planner/condition.hpp"
#include "planner/domain.hpp"
#include "planner/literal.hpp"
#include "planner/literal_set.hpp"

namespace pabt::planner {

/// One action instance of a plan search, with its literals as ids.
struct GroundAction {
  ActionInstance instance;
  /// The literal whose achievers it came from (what the step is for, in reports).
  Literal purpose;
  /// The instance's preconditions, one alternative of each of its disjunctive ones, then its
  /// context's (see `RelevantActions`).
  std::vector<LiteralId> pre;
  std::vector<LiteralId> add;
  /// The known literals its delete patterns match (wildcards resolved), less its own adds: an
  /// action never deletes what it adds (as `find_conflict` reads effects, conflict.hpp).
  std::vector<LiteralId> del;
};

/// The ground problem of one plan search: the action instances relevant to the goals, the
/// literals they mention, and which of those hold in the world now.
///
/// Relevance is backward, from the goals, as PA-BT's expansion is: the achievers of a literal
/// that is needed (a goal, or a precondition of a collected instance) are collected when it is
/// false now, or when a collected instance deletes it (it may have to be achieved again later).
/// Each literal's achievers are computed at most once (`Domain::achievers` samples continuous
/// parameters, which is the expensive part), and only for literals that may be needed.
///
/// **Precondition order.** A domain lists an instance's preconditions in the order they are to
/// be achieved (domain.hpp: "list the ones that should be checked (and achieved) first
/// first"), and PA-BT's `Sequence(pre_1 … pre_k, action)` ticks the subtree achieving `pre_j`
/// only while `pre_1 … pre_{j-1}` hold. The ground problem reads the order the same way: an
/// achiever of `pre_j` gets `pre_1 … pre_{j-1}` as extra preconditions (its *context*), one
/// ground copy per context in which the literal is needed (a context that includes another is
/// dropped; goals have none). That is domain knowledge the search needs: `reachable(arm,
/// blocker)` comes after `hand_empty(arm)` in `Pick`'s list because the arm reaches for an
/// object only with an empty hand, which the predicates' effects alone do not say.
///
/// **Disjunctions** (`Condition::any_of`, the book's Remark 7.1) are grounded as a PDDL
/// planner's translator grounds a disjunctive precondition: the action is split into one ground
/// copy per choice of one alternative from each of its disjunctive preconditions
/// (`ActionInstance::any_of_preconditions`), each copy a plain STRIPS action, so the search and
/// its heuristic need no disjunctions inside actions. Every alternative is needed, in the
/// context of the instance's plain preconditions (they are ticked first). A disjunctive goal
/// stays a disjunction: it holds in a state when any of its alternatives does (`goals_hold`),
/// and relaxed costs take its cheapest alternative. One that holds now is kept through the
/// alternatives that hold: the others are not needed.
struct RelevantActions {
  std::vector<Literal> literals;  ///< by id
  LiteralSet now;                 ///< the literals that hold in the world now
  /// One entry per goal: its alternatives (one for a plain literal), in the goal's order.
  std::vector<std::vector<LiteralId>> goals;
  /// In the order the instances were found (cheapest first per literal), one per context.
  std::vector<GroundAction> actions;
  /// Needed literals without any achiever, with the domain's reason (`why_not`).
  std::map<LiteralId, std::string> why_not;
  /// Literals whose achievers were computed: the search's counterpart of PA-BT's expansions.
  std::size_t instantiations = 0;
  /// Set when collection stopped early (a bound was reached); then the problem is incomplete.
  std::optional<std::string> stopped;

  std::optional<LiteralId> find(const Literal& literal) const;
  /// Whether every goal holds in `state` (a disjunctive one: through any alternative).
  bool goals_hold(const LiteralSet& state) const;
  /// The goal's literal, or `any_of(...)` of its alternatives.
  std::string goal_text(std::size_t goal) const;
};

/// What bounds the collection of relevant actions.
struct RelevanceBounds {
  std::size_t max_instantiations = 200;
  /// Checked between instantiations; returns a reason to stop (a time budget), or nothing.
  std::function<std::optional<std::string>()> should_stop;
};

/// Collects the relevant actions for `goals` (see `RelevantActions`), evaluating literals in
/// the world now with `holds` (each literal once).
RelevantActions collect_relevant_actions(const Domain& domain, const std::vector<Condition>& goals,
                                         const std::function<bool(const Literal&)>& holds,
                                         const RelevanceBounds& bounds);

}  // namespace pabt::planner
