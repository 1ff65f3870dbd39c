#pragma once

#include <filesystem>
#include <string>

#include "bt/tree.hpp"

namespace pabt::executive {

/// Writes DOT snapshots of a growing tree into one folder, numbered in order
/// (`003-expansion-path_clear(goal_zone#1).dot`, …, `final.dot`), and renders each as SVG
/// with Graphviz's `dot` when asked. Node names in the graphs are the tree's stable ids, so
/// consecutive snapshots can be compared node by node.
class DotSnapshots {
 public:
  /// An empty folder disables snapshots.
  DotSnapshots(std::filesystem::path dir, bool svg);
  bool enabled() const { return !dir_.empty(); }
  /// Writes one snapshot; `label` becomes part of the file name and the graph's title.
  /// `newest_subtree`: the subtree the refinement just grew, drawn marked (bt::DotOptions).
  std::filesystem::path write(const bt::Tree& tree, const std::string& label,
                              const std::string& title, bt::NodeId newest_subtree = bt::kNoNode);

 private:
  std::filesystem::path dir_;
  bool svg_;
  int count_ = 0;
};

/// Renders a DOT file to SVG next to it with `dot -Tsvg`; returns false (and says why on
/// standard error) when Graphviz is missing or fails.
bool render_svg(const std::filesystem::path& dot_file);

}  // namespace pabt::executive
