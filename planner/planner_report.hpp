#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "bt/node.hpp"
#include "planner/literal.hpp"

namespace pabt::planner {

/// Bounds on the tree's growth (docs/architecture.md step 7). When one is hit, the run ends
/// "unachievable" with the condition and the bound named — never a loop or a hang.
struct PlannerLimits {
  std::size_t max_expansions = 200;    ///< expansions in one run
  std::size_t max_depth = 16;          ///< PPA subtrees nested above a condition
  std::size_t max_tree_nodes = 20000;  ///< attached nodes
  int max_retries_per_action = 3;      ///< resamples (or plain retries) of one failed action
  int max_priority_moves = 64;         ///< moves of one conflict resolution
};

/// The new subtree's action makes false a condition that a subtree ticked before it has
/// achieved and still needs.
struct ConflictReport {
  std::string action;         ///< the action in the new subtree
  std::string deleted;        ///< the condition it makes false
  bt::NodeId blocked_by = 0;  ///< the node (to the left) that needs that condition
};

/// One step of IncreasePriority.
struct PriorityMove {
  enum class Kind {
    Left,   ///< moved left among its siblings (as far as one Sequence's steps take it)
    Up,     ///< it was first: moved out to the enclosing subtree's level, just left of it
    Carry,  ///< it was first: the enclosing subtree, which carries it, became the unit
  };
  Kind kind = Kind::Left;
  bt::NodeId unit = 0;    ///< the subtree that moved (or became the moving unit)
  bt::NodeId parent = 0;  ///< its parent after the step
  std::size_t index = 0;  ///< its index there after the step
};

/// What one expansion did, where in the tree, and how long it took.
struct ExpansionReport {
  Literal condition;
  bt::NodeId condition_node = 0;
  bt::NodeId subtree = 0;                  ///< the new PPA fallback
  std::size_t depth = 0;                   ///< PPA subtrees above it
  std::vector<std::string> alternatives;   ///< action names, in tick order
  std::vector<bt::NodeId> path;            ///< ids from the root to the new subtree (after moves)
  std::optional<ConflictReport> conflict;  ///< the conflict found, if any
  std::vector<PriorityMove> moves;
  bool conflict_resolved = true;
  bool duplicate = false;  ///< the literal was expanded elsewhere already (see refine())
  /// Alternatives were appended to the existing subtree of the literal, computed again from
  /// the world now (a stale subtree, see refine() step 5); `alternatives` lists the new ones.
  bool refreshed = false;
  double cpu_seconds = 0.0;
  std::size_t tree_size = 0;
};

/// The outcome of `PabtPlanner::refine()`.
struct RefineResult {
  enum class Kind {
    Expanded,      ///< a condition was replaced by a PPA subtree
    Resampled,     ///< a failed action drew new continuous parameters (stale refinement)
    Retried,       ///< a failed action without continuous parameters may run again
    Unachievable,  ///< nothing more can be done: `condition` and `reason` say why
  };
  Kind kind = Kind::Unachievable;
  std::optional<ExpansionReport> expansion;
  std::string action;  ///< Resampled / Retried: the action
  Literal condition;   ///< Unachievable: the condition that cannot be achieved
  std::string reason;
  double cpu_seconds = 0.0;
};

/// Running totals for the run report.
struct PlannerStats {
  std::size_t expansions = 0;
  std::size_t duplicate_expansions = 0;
  std::size_t conflicts = 0;
  std::size_t priority_moves = 0;
  std::size_t resamples = 0;
  std::size_t retries = 0;
  double cpu_seconds = 0.0;
};

}  // namespace pabt::planner
