#pragma once

// The scenario's `tree:` file (docs/scenario-format.md, "tree"): a BehaviorTree.CPP v4 XML
// subtree whose leaves are bound to the domain when a run builds its tree.

#include <vector>

#include "bt/node.hpp"
#include "executive/scenario.hpp"
#include "planner/pabt_planner.hpp"

namespace pabt::executive {

/// Builds the file's tree in the planner's tree (detached) with its leaves bound to `domain`,
/// conditions made by `planner` so that it can grow them. Throws ScenarioError at the file's
/// FILE:LINE:COL for an unknown ID, an unknown or missing port, or an action that cannot be
/// bound now.
bt::Node& build_tree_file(const TreeFileSpec& spec, bt::Tree& tree, const planner::Domain& domain,
                          planner::PabtPlanner& planner);

/// The subtrees the file puts first under PA-BT's root: the children of its root when that is
/// a `ReactiveSequence` (so that a tree exported by `pabt export`, whose root is PA-BT's, is
/// read back as it was), else its root. Erases the file's root Sequence then.
std::vector<bt::Node*> tree_file_subtrees(const TreeFileSpec& spec, bt::Tree& tree,
                                          const planner::Domain& domain,
                                          planner::PabtPlanner& planner);

}  // namespace pabt::executive
