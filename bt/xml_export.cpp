#include "bt/xml_export.hpp"

#include <map>
#include <sstream>
#include <string_view>
#include <vector>

#include "bt/leaf.hpp"
#include "bt/max_tries.hpp"
#include "bt/parallel.hpp"
#include "bt/repeat.hpp"
#include "bt/timeout.hpp"
#include "bt/tree.hpp"
#include "bt/xml_escape.hpp"

namespace pabt::bt {

namespace {

// What TreeNodesModel says about one node ID: its category and its ports.
struct ModelPort {
  std::string name;
  std::string cpp_type;
  std::string description;
};
struct ModelEntry {
  const char* category = "Action";
  std::vector<ModelPort> ports;  // in first-seen order
};

std::string attribute(std::string_view name, std::string_view value) {
  return " " + std::string(name) + "=\"" + xml_escape(value) + "\"";
}

class XmlWriter {
 public:
  explicit XmlWriter(std::ostream& out) : out_(out) {}

  void write(const Node& n, int depth) {
    switch (n.kind()) {
      case NodeKind::Condition:
      case NodeKind::Action: {
        const auto& leaf = static_cast<const Leaf&>(n);
        declare_leaf(leaf);
        // A negated condition: its predicate's leaf, named by its ID, under an Inverter named
        // as the node is.
        const bool negated = leaf.model().negated;
        if (negated) open(depth, "Inverter", n.name(), "");
        indent(depth + (negated ? 1 : 0));
        out_ << '<' << leaf.type_id() << attribute("name", negated ? leaf.type_id() : n.name());
        for (const LeafPort& p : leaf.model().ports)
          out_ << attribute(p.name, p.value);
        out_ << "/>\n";
        if (negated) close(depth, "Inverter");
        return;
      }
      case NodeKind::PpaFallback: {
        // ReactiveFallback(condition, Fallback(alternatives…)) is exactly the PPA fallback:
        // the condition is re-checked every tick and halts the running alternative when it
        // holds; v4's Fallback resumes at its running child and skips those that failed.
        const std::string name(n.name());
        open(depth, "ReactiveFallback", name, "");
        auto kids = n.children();
        if (!kids.empty()) write(*kids.front(), depth + 1);
        if (kids.size() > 1) {
          open(depth + 1, "Fallback", name + std::string(kPpaAlternativesSuffix), "");
          for (std::size_t i = 1; i < kids.size(); ++i)
            write(*kids[i], depth + 2);
          close(depth + 1, "Fallback");
        }
        close(depth, "ReactiveFallback");
        return;
      }
      default:
        break;
    }
    const auto [tag, attributes] = tag_of(n);
    open(depth, tag, n.name(), attributes);
    for (const Node* c : n.children())
      write(*c, depth + 1);
    close(depth, tag);
  }

  void write_model(int depth) {
    indent(depth);
    out_ << "<TreeNodesModel>\n";
    for (const auto& [id, entry] : model_) {
      indent(depth + 1);
      out_ << '<' << entry.category << attribute("ID", id);
      if (entry.ports.empty()) {
        out_ << "/>\n";
        continue;
      }
      out_ << ">\n";
      for (const ModelPort& p : entry.ports) {
        indent(depth + 2);
        out_ << "<input_port" << attribute("name", p.name) << attribute("type", p.cpp_type) << '>'
             << xml_escape(p.description) << "</input_port>\n";
      }
      indent(depth + 1);
      out_ << "</" << entry.category << ">\n";
    }
    indent(depth);
    out_ << "</TreeNodesModel>\n";
  }

 private:
  // Every leaf ID with the union of its instances' ports. The port's C++ type is std::string
  // (what a BehaviorTree.CPP node reads its argument as); the domain's type of the value goes
  // into the port's description, the element's text.
  void declare_leaf(const Leaf& leaf) {
    ModelEntry& e = model_[std::string(leaf.type_id())];
    e.category = leaf.kind() == NodeKind::Action ? "Action" : "Condition";
    for (const LeafPort& p : leaf.model().ports) {
      bool known = false;
      for (const ModelPort& q : e.ports)
        known = known || q.name == p.name;
      if (!known) e.ports.push_back({p.name, "std::string", p.type});
    }
  }

  std::pair<std::string, std::string> tag_of(const Node& n) {
    switch (n.kind()) {
      case NodeKind::Sequence:
        return {"ReactiveSequence", ""};
      case NodeKind::Fallback:
        return {"ReactiveFallback", ""};
      case NodeKind::SequenceWithMemory:
        return {"Sequence", ""};
      case NodeKind::FallbackWithMemory:
        return {"Fallback", ""};
      case NodeKind::Parallel: {
        const auto& p = static_cast<const Parallel&>(n);
        const std::size_t count = p.children().size();
        const std::size_t m = p.effective_threshold();
        return {"Parallel", attribute("success_count", std::to_string(m)) +
                                attribute("failure_count", std::to_string(count - m + 1))};
      }
      case NodeKind::Inverter:
        return {"Inverter", ""};
      case NodeKind::ForceSuccess:
        return {"ForceSuccess", ""};
      case NodeKind::ForceFailure:
        return {"ForceFailure", ""};
      case NodeKind::MaxTries: {
        // No built-in decorator has max-N-tries' semantics (see the header): a custom one.
        ModelEntry& e = model_[std::string(kMaxTriesId)];
        e.category = "Decorator";
        if (e.ports.empty()) {
          e.ports.push_back({std::string(kMaxTriesPort), "unsigned int",
                             "failures of the child after which it fails without ticking it"});
        }
        return {std::string(kMaxTriesId),
                attribute(kMaxTriesPort,
                          std::to_string(static_cast<const MaxTries&>(n).max_failures()))};
      }
      case NodeKind::Timeout: {
        const double s = static_cast<const Timeout&>(n).limit_seconds();
        return {"Timeout",
                attribute("msec", std::to_string(static_cast<long long>(s * 1000.0 + 0.5)))};
      }
      case NodeKind::Repeat:
        return {"Repeat",
                attribute("num_cycles", std::to_string(static_cast<const Repeat&>(n).cycles()))};
      default:
        return {std::string(to_string(n.kind())), ""};
    }
  }

  void open(int depth, std::string_view tag, std::string_view name, std::string_view attributes) {
    indent(depth);
    out_ << '<' << tag << attribute("name", name) << attributes << ">\n";
  }
  void close(int depth, std::string_view tag) {
    indent(depth);
    out_ << "</" << tag << ">\n";
  }
  void indent(int depth) {
    for (int i = 0; i < depth; ++i)
      out_ << "  ";
  }

  std::ostream& out_;
  std::map<std::string, ModelEntry> model_;
};

}  // namespace

void write_btcpp_xml(const Tree& tree, std::ostream& out, const XmlOptions& options) {
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out << "<root BTCPP_format=\"4\"" << attribute("main_tree_to_execute", options.tree_id) << ">\n";
  out << "  <BehaviorTree" << attribute("ID", options.tree_id) << ">\n";
  XmlWriter writer(out);
  if (tree.root() != nullptr) writer.write(*tree.root(), 2);
  out << "  </BehaviorTree>\n";
  writer.write_model(1);
  out << "</root>\n";
}

std::string to_btcpp_xml(const Tree& tree, const XmlOptions& options) {
  std::ostringstream out;
  write_btcpp_xml(tree, out, options);
  return out.str();
}

}  // namespace pabt::bt
