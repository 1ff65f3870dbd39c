#include "bt/dot_export.hpp"

#include <algorithm>
#include <set>
#include <sstream>
#include <unordered_map>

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

// The fill of a "… N more" box: grey, unlike any status.
constexpr const char* kFoldFill = "#eaecee";

// A control node's name drawn beside its symbol is cut after this many characters.
constexpr std::size_t kMaxCaptionChars = 40;

// `s` cut to at most `max` characters (UTF-8 code points), "…" marking the cut.
std::string shortened(std::string_view s, std::size_t max) {
  std::size_t chars = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if ((static_cast<unsigned char>(s[i]) & 0xC0) == 0x80) continue;  // a continuation byte
    if (++chars == max) {
      // Keep the whole string when this character is its last.
      std::size_t next = i + 1;
      while (next < s.size() && (static_cast<unsigned char>(s[next]) & 0xC0) == 0x80)
        ++next;
      if (next == s.size()) return std::string(s);
      return std::string(s.substr(0, i)) + "…";
    }
  }
  return std::string(s);
}

// A name that says no more than the symbol: none, or the node's kind (BehaviorTree.CPP XML
// without a name= attribute names a node by its ID).
bool is_default_name(std::string_view name) {
  static const std::set<std::string_view> ids = {
      "Sequence",    "SequenceWithMemory", "SequenceStar",     "ReactiveSequence",
      "Fallback",    "FallbackWithMemory", "ReactiveFallback", "Parallel",
      "ParallelAll", "PpaFallback"};
  return name.empty() || ids.count(name) != 0;
}

std::string format_seconds(double s) {
  std::ostringstream o;
  o << s;
  return o.str();
}

std::string_view shape_of(NodeKind kind) {
  switch (category_of(kind)) {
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

std::string_view status_fill_colour(Status s) {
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

std::string dot_caption(const DotNode& n) {
  if (category_of(n.kind) != NodeCategory::Control || n.kind == NodeKind::PpaFallback ||
      is_default_name(n.name)) {
    return n.symbol;
  }
  return n.symbol + " " + shortened(n.name, kMaxCaptionChars);
}

std::vector<DotNode> dot_nodes(const Tree& tree) {
  std::vector<DotNode> nodes;
  if (tree.root() == nullptr) return nodes;
  for_each_preorder(static_cast<const Node&>(*tree.root()), [&](const Node& n, std::size_t) {
    nodes.push_back({.id = n.id(),
                     .parent = n.parent() == nullptr ? kNoNode : n.parent()->id(),
                     .kind = n.kind(),
                     .name = std::string(n.name()),
                     .symbol = dot_label(n),
                     .status = n.status()});
  });
  return nodes;
}

namespace {

// What one node's children become in the drawing: the children shown, and in their place
// each run of consecutive folded children as one box.
struct Shown {
  std::size_t child = 0;   // index into the node list; for a fold, its first child
  std::size_t folded = 0;  // 0: the child itself; N: a "… N more" box for N children
};

// The layout of the graph being written: children lists and the marks of the options.
class DotWriter {
 public:
  DotWriter(const std::vector<DotNode>& nodes, std::ostream& out, const DotOptions& options)
      : nodes_(nodes),
        out_(out),
        options_(options),
        children_(nodes.size()),
        newest_(nodes.size(), false),
        leads_to_newest_(nodes.size(), false),
        subtree_size_(nodes.size(), 1),
        settled_(nodes.size(), true) {
    std::unordered_map<NodeId, std::size_t> index;
    for (std::size_t i = 0; i < nodes.size(); ++i)
      index.emplace(nodes[i].id, i);
    parent_.assign(nodes.size(), kNone);
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const auto p = nodes[i].parent == kNoNode ? index.end() : index.find(nodes[i].parent);
      if (p == index.end()) {
        roots_.push_back(i);
      } else {
        parent_[i] = p->second;
        children_[p->second].push_back(i);
      }
    }
    // Parents come before their children: one pass marks the newest subtree.
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      newest_[i] =
          options.newest_subtree != kNoNode &&
          (nodes[i].id == options.newest_subtree || (parent_[i] != kNone && newest_[parent_[i]]));
      if (nodes[i].id == options.newest_subtree) {
        for (std::size_t a = i; a != kNone; a = parent_[a])
          leads_to_newest_[a] = true;
      }
    }
    // Children come after their parents: one pass backwards sums the subtrees.
    for (std::size_t i = nodes.size(); i-- > 0;) {
      if (never_folded(i)) settled_[i] = false;
      if (parent_[i] == kNone) continue;
      subtree_size_[parent_[i]] += subtree_size_[i];
      if (!settled_[i]) settled_[parent_[i]] = false;
    }
  }

  bool any_newest() const {
    return std::find(newest_.begin(), newest_.end(), true) != newest_.end();
  }
  bool any_folded() const { return any_folded_; }
  bool any_finished_folded() const { return any_finished_folded_; }

  void write_all() {
    for (std::size_t r : roots_)
      write(r);
  }

 private:
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  // The folded children listed in a fold box's tooltip at most; the rest are counted.
  static constexpr std::size_t kMaxListed = 40;

  bool never_folded(std::size_t i) const {
    const DotNode& n = nodes_[i];
    return n.status == Status::Running || n.status == Status::Failure ||
           options_.keep.count(n.id) != 0 || leads_to_newest_[i];
  }

  // A finished subtree drawn as one box (DotOptions::fold_finished).
  bool folds_finished(std::size_t i) const {
    const DotNode& n = nodes_[i];
    return options_.fold_finished && parent_[i] != kNone && subtree_size_[i] > 1 && settled_[i] &&
           !newest_[i] && (n.status == Status::Success || options_.succeeded.count(n.id) != 0);
  }

  std::vector<Shown> shown_children(std::size_t i) const {
    const std::vector<std::size_t>& kids = children_[i];
    std::vector<Shown> shown;
    if (options_.max_children == 0 || kids.size() <= options_.max_children) {
      for (std::size_t c : kids)
        shown.push_back({c, 0});
      return shown;
    }
    std::vector<bool> drawn(kids.size());
    std::size_t places = options_.max_children;
    for (std::size_t k = 0; k < kids.size(); ++k) {
      drawn[k] = never_folded(kids[k]);
      if (drawn[k] && places > 0) --places;
    }
    for (std::size_t k = 0; k < kids.size() && places > 0; ++k) {
      if (!drawn[k]) {
        drawn[k] = true;
        --places;
      }
    }
    for (std::size_t k = 0; k < kids.size(); ++k) {
      if (drawn[k]) {
        shown.push_back({kids[k], 0});
      } else if (shown.empty() || shown.back().folded == 0) {
        shown.push_back({kids[k], 1});
      } else {
        ++shown.back().folded;
      }
    }
    return shown;
  }

  void write(std::size_t i) {
    if (folds_finished(i)) {
      write_finished(i);
      return;
    }
    const DotNode& n = nodes_[i];
    const bool is_new = newest_[i];
    out_ << "  n" << n.id << " [label=\"" << escape(dot_caption(n));
    if (options_.show_ids) out_ << "\\n#" << n.id;
    out_ << "\", shape=" << shape_of(n.kind) << ", fillcolor=\"" << status_fill_colour(n.status)
         << "\"";
    if (n.kind == NodeKind::PpaFallback) out_ << ", peripheries=2";
    if (is_new) out_ << ", color=\"" << kNewestColour << "\", penwidth=2.5";
    const NodeCategory category = category_of(n.kind);
    if (category == NodeCategory::Control || category == NodeCategory::Decorator) {
      out_ << ", tooltip=\"" << escape(n.name) << "\"";
    }
    out_ << "];\n";
    const std::vector<Shown> shown = shown_children(i);
    for (const Shown& s : shown) {
      out_ << "  n" << n.id << " -> " << dot_name(i, s);
      if (is_new) out_ << " [color=\"" << kNewestColour << "\", penwidth=2]";
      out_ << ";\n";
    }
    for (const Shown& s : shown) {
      if (s.folded == 0) {
        write(s.child);
      } else {
        write_fold(i, s);
      }
    }
  }

  std::string dot_name(std::size_t parent, const Shown& s) const {
    if (s.folded == 0) return "n" + std::to_string(nodes_[s.child].id);
    const std::vector<std::size_t>& kids = children_[parent];
    const auto k = std::find(kids.begin(), kids.end(), s.child) - kids.begin();
    return "fold" + std::to_string(nodes_[parent].id) + "_" + std::to_string(k);
  }

  // A folded child as its fold box lists it: its caption, with the name a PPA fallback or a
  // decorator leaves to its tooltip ("?* PPA in_region(obj_3, goal)").
  static std::string fold_entry(const DotNode& c) {
    const std::string caption = dot_caption(c);
    const bool name_left_out =
        c.kind == NodeKind::PpaFallback || category_of(c.kind) == NodeCategory::Decorator;
    return name_left_out && !c.name.empty() ? caption + " " + c.name : caption;
  }

  void write_fold(std::size_t parent, const Shown& s) {
    any_folded_ = true;
    const std::vector<std::size_t>& kids = children_[parent];
    const auto first = std::find(kids.begin(), kids.end(), s.child) - kids.begin();
    // Written escaped already: the lines are joined by DOT's "\n".
    std::string listed = "folded:";
    for (std::size_t k = 0; k < s.folded && k < kMaxListed; ++k) {
      const DotNode& c = nodes_[kids[first + static_cast<std::ptrdiff_t>(k)]];
      listed += "\\n" + escape(fold_entry(c)) + " #" + std::to_string(c.id);
      if (c.status != Status::Idle) listed += " " + std::string(to_string(c.status));
    }
    if (s.folded > kMaxListed)
      listed += "\\nand " + std::to_string(s.folded - kMaxListed) + " more";
    out_ << "  " << dot_name(parent, s) << " [label=\"… " << s.folded
         << " more\", shape=box, style=\"filled,dashed\", fillcolor=\"" << kFoldFill
         << "\", fontcolor=\"#555555\"";
    if (newest_[parent]) out_ << ", color=\"" << kNewestColour << "\", penwidth=2.5";
    out_ << ", tooltip=\"" << listed << "\"];\n";
  }

  // The nodes of the subtree at `i`, parents first.
  void collect(std::size_t i, std::vector<std::size_t>& out) const {
    out.push_back(i);
    for (std::size_t c : children_[i])
      collect(c, out);
  }

  void write_finished(std::size_t i) {
    any_finished_folded_ = true;
    const DotNode& n = nodes_[i];
    const std::string name = is_default_name(n.name) || category_of(n.kind) != NodeCategory::Control
                                 ? dot_caption(n)
                                 : shortened(n.name, kMaxCaptionChars);
    std::vector<std::size_t> members;
    collect(i, members);
    std::string listed = "finished, folded:";
    for (std::size_t k = 0; k < members.size() && k < kMaxListed; ++k) {
      const DotNode& c = nodes_[members[k]];
      listed += "\\n" + escape(fold_entry(c)) + " #" + std::to_string(c.id);
      if (c.status != Status::Idle) listed += " " + std::string(to_string(c.status));
    }
    if (members.size() > kMaxListed)
      listed += "\\nand " + std::to_string(members.size() - kMaxListed) + " more";
    out_ << "  n" << n.id << " [label=\"✓ " << escape(name) << " — " << members.size() << " nodes";
    if (options_.show_ids) out_ << "\\n#" << n.id;
    out_ << "\", shape=box, style=\"filled,rounded\", fillcolor=\""
         << status_fill_colour(Status::Success) << "\", tooltip=\"" << listed << "\"];\n";
  }

  const std::vector<DotNode>& nodes_;
  std::ostream& out_;
  const DotOptions& options_;
  std::vector<std::vector<std::size_t>> children_;
  std::vector<std::size_t> parent_, roots_;
  std::vector<bool> newest_, leads_to_newest_;
  std::vector<std::size_t> subtree_size_;
  std::vector<bool> settled_;  // no node of the subtree runs, fails or is kept
  bool any_folded_ = false;
  bool any_finished_folded_ = false;
};

}  // namespace

void write_dot(const std::vector<DotNode>& nodes, std::ostream& out, const DotOptions& options) {
  out << "digraph \"" << escape(options.graph_name) << "\" {\n";
  out << "  graph [ordering=out, rankdir=TB, nodesep=0.25, ranksep=0.4, fontname=\"Helvetica\"";
  if (!options.title.empty()) out << ", labelloc=t, label=\"" << escape(options.title) << "\"";
  out << "];\n";
  out << "  node [style=filled, fontname=\"Helvetica\", fontsize=11, margin=\"0.08,0.04\"];\n";
  out << "  edge [arrowhead=none];\n";
  DotWriter writer(nodes, out, options);
  writer.write_all();
  if (options.legend) {
    // Names that no tree node has (those are `n<id>` and `fold<id>_<k>`), chained invisibly so
    // that they stack.
    out << "  subgraph cluster_legend {\n"
        << "    label=\"legend\"; style=dashed; fontsize=10; margin=6;\n"
        << "    node [shape=box, fontsize=9, margin=\"0.05,0.02\", width=0, height=0];\n";
    const std::pair<const char*, Status> entries[] = {{"RUNNING", Status::Running},
                                                      {"SUCCESS", Status::Success},
                                                      {"FAILURE", Status::Failure},
                                                      {"IDLE (not ticked)", Status::Idle}};
    std::vector<std::string> chain;
    for (const auto& [text, status] : entries) {
      chain.push_back("legend" + std::to_string(chain.size()));
      out << "    " << chain.back() << " [label=\"" << text << "\", fillcolor=\""
          << status_fill_colour(status) << "\"];\n";
    }
    chain.push_back("legend4");
    out << "    legend4 [label=\"PPA fallback\", peripheries=2, fillcolor=\"#ffffff\"];\n";
    if (writer.any_newest()) {
      chain.push_back("legend5");
      out << "    legend5 [label=\"grown by the newest refinement\", color=\"" << kNewestColour
          << "\", penwidth=2.5, fillcolor=\"#ffffff\"];\n";
    }
    if (writer.any_folded()) {
      chain.push_back("legend_folded");
      out << "    legend_folded [label=\"… N more: children folded (the tooltip lists them)\", "
             "style=\"filled,dashed\", fillcolor=\""
          << kFoldFill << "\", fontcolor=\"#555555\"];\n";
    }
    if (writer.any_finished_folded()) {
      chain.push_back("legend_finished");
      out << "    legend_finished [label=\"✓ A — N nodes: a finished subtree folded (the tooltip "
             "lists it)\", style=\"filled,rounded\", fillcolor=\""
          << status_fill_colour(Status::Success) << "\"];\n";
    }
    chain.push_back("legend_notation");
    out << "    legend_notation [shape=plaintext, style=\"\", label=\"→ Sequence   ? Fallback   "
           "⇉ Parallel   * with memory\\l→ A: a Sequence named A; PA-BT's runs action A once "
           "A's preconditions hold\\l\"];\n";
    out << "    ";
    for (std::size_t k = 0; k < chain.size(); ++k)
      out << (k == 0 ? "" : " -> ") << chain[k];
    out << " [style=invis];\n"
        << "  }\n";
  }
  out << "}\n";
}

void write_dot(const Tree& tree, std::ostream& out, const DotOptions& options) {
  write_dot(dot_nodes(tree), out, options);
}

std::string to_dot(const Tree& tree, const DotOptions& options) {
  std::ostringstream out;
  write_dot(tree, out, options);
  return out.str();
}

}  // namespace pabt::bt
