#include "bt/dot_export.hpp"

#include <set>
#include <sstream>

#include "bt/max_tries.hpp"
#include "bt/parallel.hpp"
#include "bt/repeat.hpp"
#include "bt/timeout.hpp"
#include "bt/traversal.hpp"
#include "bt/tree.hpp"

namespace pabt::bt {

namespace {

std::string escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out.push_back('\\');
    out.push_back(c);
  }
  return out;
}

std::string_view fill_colour(Status s) {
  switch (s) {
    case Status::Running:
      return "#f7dc6f";
    case Status::Success:
      return "#82e0aa";
    case Status::Failure:
      return "#f1948a";
    case Status::Idle:
      return "#ffffff";
  }
  return "#ffffff";
}

std::string format_seconds(double s) {
  std::ostringstream o;
  o << s;
  return o.str();
}

std::string_view shape_of(const Node& n) {
  switch (n.category()) {
    case NodeCategory::Decorator:
      return "diamond";
    case NodeCategory::Condition:
      return "ellipse";
    default:
      return "box";
  }
}

}  // namespace

std::string dot_label(const Node& n) {
  switch (n.kind()) {
    case NodeKind::Sequence:
      return "→";
    case NodeKind::SequenceWithMemory:
      return "→*";
    case NodeKind::Fallback:
      return "?";
    case NodeKind::FallbackWithMemory:
      return "?*";
    case NodeKind::PpaFallback:
      return "?* PPA";
    case NodeKind::Parallel: {
      const auto& p = static_cast<const Parallel&>(n);
      return "⇉ " + std::to_string(p.success_threshold()) + "/" +
             std::to_string(p.children().size());
    }
    case NodeKind::Inverter:
      return "Inverter";
    case NodeKind::MaxTries:
      return "max " + std::to_string(static_cast<const MaxTries&>(n).max_failures()) + " tries";
    case NodeKind::Timeout:
      return "max " + format_seconds(static_cast<const Timeout&>(n).limit_seconds()) + " s";
    case NodeKind::Repeat: {
      const int c = static_cast<const Repeat&>(n).cycles();
      return c < 0 ? "Repeat ∞" : "Repeat " + std::to_string(c);
    }
    case NodeKind::ForceSuccess:
      return "ForceSuccess";
    case NodeKind::ForceFailure:
      return "ForceFailure";
    case NodeKind::Condition:
    case NodeKind::Action:
      return std::string(n.name());
  }
  return std::string(n.name());
}

// The colour of the subtree grown by the newest refinement (outline and edges).
constexpr const char* kNewestColour = "#1f5fd6";

void write_dot(const Tree& tree, std::ostream& out, const DotOptions& options) {
  std::set<NodeId> newest;
  if (const Node* grown =
          options.newest_subtree == kNoNode ? nullptr : tree.find(options.newest_subtree)) {
    for_each_preorder(*grown, [&](const Node& n, std::size_t) { newest.insert(n.id()); });
  }
  out << "digraph \"" << escape(options.graph_name) << "\" {\n";
  out << "  graph [ordering=out, rankdir=TB, nodesep=0.25, ranksep=0.4, fontname=\"Helvetica\"";
  if (!options.title.empty()) out << ", labelloc=t, label=\"" << escape(options.title) << "\"";
  out << "];\n";
  out << "  node [style=filled, fontname=\"Helvetica\", fontsize=11, margin=\"0.08,0.04\"];\n";
  out << "  edge [arrowhead=none];\n";
  if (tree.root() != nullptr) {
    for_each_preorder(static_cast<const Node&>(*tree.root()), [&](const Node& n, std::size_t) {
      out << "  n" << n.id() << " [label=\"" << escape(dot_label(n));
      if (options.show_ids) out << "\\n#" << n.id();
      out << "\", shape=" << shape_of(n) << ", fillcolor=\"" << fill_colour(n.status()) << "\"";
      if (n.kind() == NodeKind::PpaFallback) out << ", peripheries=2";
      const bool is_new = newest.count(n.id()) != 0;
      if (is_new) out << ", color=\"" << kNewestColour << "\", penwidth=2.5";
      if (n.category() == NodeCategory::Control || n.category() == NodeCategory::Decorator) {
        out << ", tooltip=\"" << escape(n.name()) << "\"";
      }
      out << "];\n";
      for (const Node* c : n.children()) {
        out << "  n" << n.id() << " -> n" << c->id();
        if (is_new) out << " [color=\"" << kNewestColour << "\", penwidth=2]";
        out << ";\n";
      }
    });
  }
  if (options.legend) {
    // Names that no tree node has (those are `n<id>`), chained invisibly so that they stack.
    out << "  subgraph cluster_legend {\n"
        << "    label=\"legend\"; style=dashed; fontsize=10; margin=6;\n"
        << "    node [shape=box, fontsize=9, margin=\"0.05,0.02\", width=0, height=0];\n";
    const std::pair<const char*, Status> entries[] = {{"RUNNING", Status::Running},
                                                      {"SUCCESS", Status::Success},
                                                      {"FAILURE", Status::Failure},
                                                      {"IDLE (not ticked)", Status::Idle}};
    int i = 0;
    for (const auto& [text, status] : entries) {
      out << "    legend" << i++ << " [label=\"" << text << "\", fillcolor=\""
          << fill_colour(status) << "\"];\n";
    }
    out << "    legend" << i
        << " [label=\"PPA fallback\", peripheries=2, fillcolor=\"#ffffff\"];\n";
    if (!newest.empty()) {
      out << "    legend5 [label=\"grown by the newest refinement\", color=\"" << kNewestColour
          << "\", penwidth=2.5, fillcolor=\"#ffffff\"];\n";
    }
    out << "    legend0 -> legend1 -> legend2 -> legend3 -> legend4"
        << (newest.empty() ? "" : " -> legend5") << " [style=invis];\n"
        << "  }\n";
  }
  out << "}\n";
}

std::string to_dot(const Tree& tree, const DotOptions& options) {
  std::ostringstream out;
  write_dot(tree, out, options);
  return out.str();
}

}  // namespace pabt::bt
