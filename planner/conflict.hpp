#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bt/tree.hpp"
#include "planner/literal.hpp"
#include "planner/planner_report.hpp"

namespace pabt::planner {

class LiteralCondition;

/// What the actions of a new subtree make true and false.
struct ActionEffects {
  std::string action;
  std::vector<Literal> adds;
  std::vector<Literal> deletes;  ///< may use `*`
};

/// Which literal each of the planner's condition nodes checks, by node id, so that conflict
/// checks read a table instead of casting every node they pass.
class LiteralIndex {
 public:
  void add(const LiteralCondition& condition);
  /// Marks `guard`, a `Fallback(served, subtree)` whose first child is a planner condition:
  /// `subtree` is needed only while `served` does not hold (a precondition hoisted out of the
  /// PPA subtree of `served`).
  void add_guard(const bt::Node& guard);
  /// The literal a subtree stands for when it sits in a Sequence: a planner condition's own
  /// literal, a PPA subtree's condition's literal, a guard's subtree's literal. Null for
  /// anything else.
  const Literal* achieved_by(const bt::Node& node) const;
  /// For a guard, the literal whose truth makes its subtree unnecessary; null otherwise.
  const Literal* served_by(const bt::Node& node) const;

  /// Marks `disjunction`, a `Fallback` of a disjunctive goal's or precondition's alternatives
  /// (the book's Remark 7.1), each a planner condition or the PPA subtree it grew into.
  void add_disjunction(const bt::Node& disjunction);
  /// For a disjunction: its alternatives' literals, in order; empty for anything else.
  std::vector<const Literal*> alternatives(const bt::Node& node) const;
  /// For a disjunction: the alternatives the tree holds it through (see `find_conflict`).
  std::vector<const Literal*> relied_on(const bt::Node& node) const;

 private:
  bool is_guard(const bt::Node& node) const;
  bool is_disjunction(const bt::Node& node) const;
  std::vector<const Literal*> by_id_;
  std::vector<bool> guards_;
  std::vector<bool> disjunctions_;
};

/// Builds a guard for a subtree hoisted out of the PPA subtree of `served`: a detached
/// `Fallback(served, …)` holding only its condition, marked in the planner's `LiteralIndex`.
using GuardMaker = std::function<bt::ControlNode&(const Literal& served)>;

/// PA-BT's `Conflict`: the first condition that is ticked before `unit` (a left sibling in an
/// enclosing Sequence, at any level up to the root), that the sequence still needs, and that
/// one of the `effects` makes false. An action never conflicts with what it adds itself. A
/// guard's subtree is not needed by what comes after a sibling that achieves the guard's
/// literal: by the time that is ticked, the literal holds.
///
/// A disjunction (`any_of(a, b)`) is made false only when all its alternatives are, so an
/// effect undoes it when it makes false every alternative the tree holds it through and makes
/// none true. The tree holds it through the last alternative it grew a PPA subtree for: a
/// Fallback ticks alternative k only when 1 … k-1 failed, and PA-BT expands the first failing
/// condition it reaches, so alternatives before it had failed and those after it are not
/// needed. With no alternative grown, the disjunction held through the world, by whichever
/// alternative holds, which the tree does not know: then only an effect that makes every
/// alternative false undoes it for sure. (Counting each alternative as a plain precondition
/// would call an action that makes `served(tea)` false a conflict with `any_of(served(tea),
/// served(coffee))` held through the coffee.)
std::optional<ConflictReport> find_conflict(const bt::Node& unit,
                                            const std::vector<ActionEffects>& effects,
                                            const LiteralIndex& literals);

/// The goal-level step of `IncreasePriority`: when `subtree` lies in the subtree of a goal G
/// (a child of the root Sequence) and one of the `effects` makes false a goal to the left of G,
/// G moves, whole, just left of the leftmost such goal (never past the first
/// `protected_root_children`). Returns whether it moved (recorded in `moves` as a `Left` step
/// of G).
///
/// A conflict between goals is one of order: G needs what undoes the other goal (moving aside
/// an object another goal put in the way). Reaching G first keeps G's steps together under G;
/// hoisting only the precondition that conflicts (a `reachable(arm, bay_2#1)` or
/// `path_clear(bay_2#1)`) would make a passing state of G a requirement of the whole run, and
/// the robot would drive between that place and the other goal's for ever
/// (ConflictOrder.*, tests/planner/goal_order_test.cpp).
bool move_goal_ahead(bt::Tree& tree, bt::Node& subtree, const std::vector<ActionEffects>& effects,
                     const LiteralIndex& literals, std::size_t protected_root_children,
                     std::vector<PriorityMove>& moves);

/// PA-BT's `IncreasePriority`, repeated until no conflict remains.
///
/// First, between goals, `move_goal_ahead`. Then the subtree that moves (the *unit*) starts as
/// the new subtree. While a conflict with a condition C remains:
/// - if a sibling to its left in its Sequence conflicts, it moves left, just ahead of the
///   leftmost one (the steps of one place left at a time, taken as one jump), and past no
///   other sibling: a precondition that nothing undoes keeps its place ahead of it (the
///   `blocks(object, place)` that makes a MoveAside apply at all stays first);
/// - when none does, the conflict is above, and it leaves its parent's level. Let Q be the
/// enclosing subtree that sits in
///   a Sequence (for a precondition of a PPA alternative: that PPA). If C is a sibling of Q,
///   the unit moves out to Q's level, just left of Q; otherwise Q, carrying the unit, becomes
///   the unit and climbs in its place.
///
/// So a new subtree climbs together with the subtree it serves until it reaches the level of
/// the condition it conflicts with, and there the precondition that needs it is hoisted ahead
/// of that condition. In the classic case (the robot holds the cube and must put it down to
/// pick the sphere that blocks its way to the goal) the result is `→(path_clear…,
/// holding(cube), robot_at(goal)…, Place)`: clear the way, which needs the free hand, then
/// hold the cube. Tearing the `hand_empty` subtree itself out to that level would instead put
/// two conditions that no state satisfies together, `hand_empty` and `holding(cube)`, into one
/// Sequence, and the robot would put the cube down and pick it up again for ever.
///
/// A unit hoisted out of the PPA subtree of a literal `L` is needed only for `L`, so it is
/// hoisted inside a guard, `Fallback(L, unit)` (made by `make_guard`), which then moves as the
/// unit. Bare, it would stay a requirement of the whole Sequence after `L` holds: a
/// `reachable(arm, bin#8)` hoisted to the root, ahead of the goal whose cube it let the robot
/// move aside, kept the robot at the bin for good, and every later goal's MoveTo conflicted
/// with it.
///
/// The first `protected_root_children` children of the root (the safety subtrees) are never
/// passed: nothing is placed ahead of them. Returns false when the conflict could not be
/// resolved within `max_moves` steps or without passing them.
bool increase_priority(bt::Tree& tree, bt::Node& subtree, const std::vector<ActionEffects>& effects,
                       const LiteralIndex& literals, std::size_t protected_root_children,
                       int max_moves, std::vector<PriorityMove>& moves,
                       const GuardMaker& make_guard);

}  // namespace pabt::planner
