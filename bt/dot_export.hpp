#pragma once

#include <cstddef>
#include <optional>
#include <ostream>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "bt/node.hpp"

namespace pabt::bt {

class Tree;

/// A node with more children than this is folded by default (`DotOptions::max_children`).
/// Twelve keeps a level of a tree within a screen's width at the default font; the PA-BT
/// trees of the library have at most a handful of alternatives per PPA fallback, while a
/// 50-object rearrangement's goal sequence has 50 children.
inline constexpr std::size_t kDefaultMaxDotChildren = 12;

/// Options for `write_dot`.
struct DotOptions {
  std::string graph_name = "behavior_tree";
  /// Shown as the graph's label (for example "after expansion 3 of in_region(cube, goal)").
  std::string title;
  /// Show each node's id ("#12") under its label.
  bool show_ids = true;
  /// Add a legend of the fill colours and the PPA fallback's double border (a dashed box of
  /// sample nodes beside the tree), for snapshots read without this page of documentation.
  bool legend = false;
  /// The subtree the newest refinement grew (its root: the new PPA fallback): its nodes and
  /// edges are drawn in bold blue, so that a reader of a snapshot sees what the step added.
  /// `kNoNode`: nothing is marked.
  NodeId newest_subtree = kNoNode;
  /// Folding of wide nodes: a node with more children than this draws `max_children` of them
  /// and, for each run of consecutive children left out, one dashed "… N more" box whose
  /// tooltip lists them. Never left out: a RUNNING or FAILURE child, a child in `keep`, and
  /// the child leading to `newest_subtree`; the other places go to the first children in
  /// tick order. 0: never fold.
  std::size_t max_children = kDefaultMaxDotChildren;
  /// Nodes never folded away besides the running and failed ones (the replay page passes every
  /// node that runs or fails while a version of the tree is shown, since one drawing serves
  /// many ticks).
  std::set<NodeId> keep = {};
  /// Folding of finished subtrees: a subtree whose root SUCCEEDED (its status, or listed in
  /// `succeeded`) and none of whose nodes is RUNNING, FAILURE or in `keep`, which is not the
  /// newest subtree, does not lie in it and does not lead to it, is drawn as one box
  /// "✓ NAME — N nodes" filled as a success, its tooltip listing the nodes. Nodes under such a
  /// root left IDLE are alternatives it did not need (a PPA fallback whose condition holds
  /// ticks nothing else). The tree's root and single nodes are never folded this way. Off here,
  /// so that snapshots show every node; `pabt dot` and the replay page turn it on.
  bool fold_finished = false;
  /// Nodes counted as SUCCEEDED for `fold_finished` besides those whose status is SUCCESS (the
  /// replay page draws every node IDLE and passes those that succeeded at every tick the
  /// drawing serves).
  std::set<NodeId> succeeded = {};
};

/// One node as the DOT writer sees it: what a `Tree` holds, or what a trace's `tree` line
/// gives (docs/trace-format.md), so that snapshots, `pabt dot` and the replay page draw trees
/// with one piece of code.
struct DotNode {
  NodeId id = kNoNode;
  NodeId parent = kNoNode;  ///< kNoNode for the root
  NodeKind kind = NodeKind::Action;
  std::string name;
  std::string symbol;  ///< `dot_label` of the node ("→", "?* PPA", a leaf's name)
  Status status = Status::Idle;
};

/// The attached tree's nodes, parents before children, children in tick order.
std::vector<DotNode> dot_nodes(const Tree& tree);

/// Writes the attached tree as Graphviz DOT, in the thesis' notation: boxes labelled "→"
/// (Sequence), "?" (Fallback), "⇉ M/N" (Parallel), "*" added for memory ("→*", "?*"), the PPA
/// fallback as "?* PPA" with a double border, rhombi for decorators, boxes for actions and
/// ovals for conditions. A control node's name follows its symbol ("→ Place(cube, goal)": the
/// Sequence PA-BT builds for an action, preconditions then the action; "? unless near(goal)"),
/// except the PPA fallback's, which is its first child. Children are drawn in tick order; each
/// node is filled with the colour of its last status (`status_fill_colour`). DOT node names
/// are the stable ids (`n12`), so two snapshots of one growing tree line up; a fold box is
/// `fold<parent>_<index of its first child>`; a folded finished subtree keeps its root's name. `dot
/// -Tsvg` renders the output.
void write_dot(const Tree& tree, std::ostream& out, const DotOptions& options = {});
std::string to_dot(const Tree& tree, const DotOptions& options = {});
/// The same from a node list (parents before children, children in tick order).
void write_dot(const std::vector<DotNode>& nodes, std::ostream& out,
               const DotOptions& options = {});

/// The label the DOT export gives a node (its symbol or name, without the id). The trace
/// records it in its node tables.
std::string dot_label(const Node& node);

/// The text drawn in a node's box, without the id: `symbol`, followed for a named control
/// node by its name, shortened to about 40 characters with "…" (the tooltip has it whole).
std::string dot_caption(const DotNode& node);

/// The fill colour of a status, in snapshots, `pabt dot` and on the replay page.
std::string_view status_fill_colour(Status status);

}  // namespace pabt::bt
