#pragma once

#include <ostream>
#include <string>
#include <string_view>

#include "bt/node.hpp"

namespace pabt::bt {

class Tree;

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
};

/// Writes the attached tree as Graphviz DOT, in the thesis' notation: boxes labelled "→"
/// (Sequence), "?" (Fallback), "⇉ M/N" (Parallel), "*" added for memory ("→*", "?*"), the PPA
/// fallback as "?* PPA" with a double border, rhombi for decorators, boxes for actions and
/// ovals for conditions. Children are drawn in tick order; each node is filled with the
/// colour of its last status (RUNNING yellow, SUCCESS green, FAILURE red, IDLE white). DOT
/// node names are the stable ids (`n12`), so two snapshots of one growing tree line up.
/// `dot -Tsvg` renders the output.
void write_dot(const Tree& tree, std::ostream& out, const DotOptions& options = {});
std::string to_dot(const Tree& tree, const DotOptions& options = {});

/// The label the DOT export gives a node (its symbol or name, without the id).
std::string dot_label(const Node& node);

}  // namespace pabt::bt
