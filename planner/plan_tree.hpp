#pragma once

#include <functional>
#include <string>
#include <vector>

#include "bt/sequence.hpp"
#include "bt/tree.hpp"
#include "planner/domain.hpp"
#include "planner/sequence_planner.hpp"

namespace pabt::planner {

/// Evaluates a literal for a condition node: `Domain::bind` unless the caller routes some
/// literals elsewhere.
using LiteralBinder = std::function<std::function<bool()>(const Literal&)>;

/// Compiles a complete plan into the static tree a plan-then-execute executive runs:
///
///     Sequence*(name,  Sequence*(pre_1 … pre_k, PPA(effects_1, action_1)),  Sequence*(…),  …)
///
/// **Between steps** the tree is not reactive: both sequences have memory
/// (`bt::SequenceWithMemory`), so a completed step is not ticked again and a condition it
/// needed that stops holding later goes unnoticed. **A step** checks its preconditions once,
/// when it starts, and then runs its action; a reactive step would fail its own action the
/// moment the action makes a precondition false (closing the gripper ends `hand_empty(arm)`
/// before `Pick` has lifted the object). A precondition that is false when its step is due,
/// or an action that fails, makes the whole tree return FAILURE: the plan is broken.
///
/// **An action is done** when it succeeds, or as soon as everything it adds holds: the action
/// sits under a one-alternative PPA fallback whose condition is its effects (a `Sequence` of
/// them when there are several), so it is skipped when they hold already and halted when they
/// come true. Execution monitors usually judge a durative action by its effects; the domain's
/// actions are written for it, too (`WaitUntilClear` waits until its goal holds and is
/// stopped by it; PA-BT halts a `Place` as soon as the object rests in the region), and the
/// run report counts such a halt as a completion, as it does PA-BT's.
///
/// A disjunctive precondition (`ActionInstance::any_of_preconditions`) is a `Fallback` named
/// `any_of(...)` of its alternatives' conditions, after the plain ones, as in PA-BT's tree.
///
/// Steps are named `step N: <instance>`, effects monitors `done: <instance>`.
///
/// Conditions are evaluated through `bind` (empty: `domain.bind`), bound once per node as
/// PA-BT's are; actions are made by the instances (`ActionInstance::make_action`), named after
/// them and typed by their templates, as PA-BT's are. The nodes are created in `tree` and not
/// attached.
bt::SequenceWithMemory& build_plan_tree(bt::Tree& tree, const Domain& domain,
                                        const std::vector<PlanStep>& steps, const std::string& name,
                                        const LiteralBinder& bind = {});

}  // namespace pabt::planner
