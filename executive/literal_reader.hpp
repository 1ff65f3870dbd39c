#pragma once

// Literals written in a scenario file (goals, safety conditions, expected conditions, action
// names), parsed with planner::parse_literal and checked against the predicates the executive
// knows, with errors that point inside the string.

#include "executive/load_context.hpp"
#include "planner/literal.hpp"

namespace pabt::executive {

/// What a literal is for, which decides what it may contain.
enum class LiteralUse {
  Goal,          ///< ground: no `*`, no `_`; predicate, arity and argument types checked
  GoalTemplate,  ///< a for_each goal: like Goal, with `_` (at least once) for the object
  Condition,     ///< an expected condition: like Goal, but `*` is allowed
  ActionName,    ///< `Pick`, `MoveTo(ball)`, `Push(*)`: syntax only (actions are not predicates)
};

/// Parses the literal at `item` (every option of a `{choice}`), checks it for `use` and
/// registers its arguments' name checks with `ctx`. Throws ScenarioError.
planner::Literal read_literal(LoadContext& ctx, const Item& item, LiteralUse use);

/// Reads an action name as expectations and faults write it: a glob pattern over the names of
/// action instances as traces show them (`Pick`, `Pick*(arm, ball)`, `MoveTo(arm, bin#*)`,
/// `GoTo(push(ball))`). Instance names hold bound places (`goal_zone#1`) and nested names, so
/// this is its own small grammar rather than a literal: names of letters, digits and
/// `_ - . # *`, balanced parentheses, commas. Throws ScenarioError pointing into the string.
std::string read_action_pattern(LoadContext& ctx, const Item& item);

/// True for the scene's parameter types: object, region, arm, place, mover.
bool is_known_parameter_type(const std::string& type);
/// The domain's own parameter type `name` among `options.types`; nullptr when there is none.
const ParameterType* find_parameter_type(const LoadOptions& options, const std::string& name);

/// The 0-based offset of the predicate (index 0) and of each argument (index i + 1) in the
/// text of a literal that `planner::parse_literal` accepted.
std::vector<std::size_t> literal_token_offsets(std::string_view text);

}  // namespace pabt::executive
