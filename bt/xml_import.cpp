#include "bt/xml_import.hpp"

#include <charconv>
#include <map>
#include <set>

#include "bt/decorator.hpp"
#include "bt/fallback.hpp"
#include "bt/max_tries.hpp"
#include "bt/parallel.hpp"
#include "bt/ppa_fallback.hpp"
#include "bt/repeat.hpp"
#include "bt/sequence.hpp"
#include "bt/timeout.hpp"
#include "bt/tree.hpp"
#include "bt/xml_export.hpp"

namespace pabt::bt {

namespace {

// BT.CPP's built-ins that pabt cannot run with the same semantics, and why.
const std::map<std::string, std::string, std::less<>>& unsupported() {
  static const std::map<std::string, std::string, std::less<>> m = {
      {"SequenceWithMemory",
       "BT.CPP's SequenceWithMemory keeps its place after a failure; no pabt node does (use "
       "Sequence: the thesis' Sequence*)"},
      {"RetryUntilSuccessful",
       "RetryUntilSuccessful retries within one tick and forgets its count when halted; pabt's "
       "max-N-tries is the custom decorator MaxTries"},
      {"SubTree", "SubTree is not supported: write the subtree in place"},
      {"ParallelAll", "ParallelAll has no pabt equivalent (use Parallel)"},
      {"IfThenElse", "IfThenElse has no pabt equivalent"},
      {"WhileDoElse", "WhileDoElse has no pabt equivalent"},
      {"KeepRunningUntilFailure", "KeepRunningUntilFailure has no pabt equivalent"},
      {"RunOnce", "RunOnce has no pabt equivalent"},
      {"Delay", "Delay has no pabt equivalent"},
      {"Precondition", "Precondition has no pabt equivalent"},
      {"Script", "Script has no pabt equivalent"},
      {"ScriptCondition", "ScriptCondition has no pabt equivalent"},
      {"AlwaysSuccess", "AlwaysSuccess has no pabt equivalent"},
      {"AlwaysFailure", "AlwaysFailure has no pabt equivalent"},
      {"Switch2", "Switch nodes have no pabt equivalent"},
      {"ReactiveSequenceWithMemory", "not a BT.CPP node"},
  };
  return m;
}

class Importer {
 public:
  Importer(Tree& tree, const XmlLeafMaker& make_leaf) : tree_(tree), make_leaf_(make_leaf) {}

  Node& document(std::string_view text) {
    const XmlElement root = read_xml(text);
    if (root.name != "root")
      fail(root.at, "the root element must be <root>, not <" + root.name + ">");
    const XmlAttribute* format = root.attribute("BTCPP_format");
    if (format == nullptr) fail(root.at, "<root> needs BTCPP_format=\"4\"");
    if (format->value != "4") {
      fail(format->at, "BTCPP_format is \"" + format->value + "\"; only version 4 is read");
    }
    const XmlAttribute* main = root.attribute("main_tree_to_execute");
    const XmlElement* chosen = nullptr;
    std::size_t trees = 0;
    for (const XmlElement& c : root.children) {
      if (c.name == "TreeNodesModel") {
        read_model(c);
      } else if (c.name == "BehaviorTree") {
        ++trees;
        const XmlAttribute* id = c.attribute("ID");
        if (main == nullptr || (id != nullptr && id->value == main->value)) {
          if (chosen == nullptr) chosen = &c;
        }
      } else if (c.name == "include") {
        fail(c.at, "<include> is not supported: put the tree in this file");
      } else {
        fail(c.at, "unexpected <" + c.name + "> in <root>");
      }
    }
    if (chosen == nullptr) {
      fail(main != nullptr ? main->at : root.at,
           main != nullptr ? "no <BehaviorTree ID=\"" + main->value + "\">" : "no <BehaviorTree>");
    }
    if (main == nullptr && trees > 1) {
      fail(root.at, "several <BehaviorTree>s and no main_tree_to_execute");
    }
    if (chosen->children.size() != 1) {
      fail(chosen->at, "<BehaviorTree> must have exactly one child");
    }
    return node(chosen->children.front());
  }

 private:
  [[noreturn]] static void fail(XmlPosition at, std::string message) {
    throw XmlError{at, std::move(message)};
  }

  void read_model(const XmlElement& model) {
    for (const XmlElement& e : model.children) {
      const XmlAttribute* id = e.attribute("ID");
      if (id == nullptr) fail(e.at, "<" + e.name + "> in <TreeNodesModel> needs an ID");
      declared_[id->value] = e.name;
      for (const XmlElement& port : e.children) {
        const XmlAttribute* name = port.attribute("name");
        if (name != nullptr) port_types_[{id->value, name->value}] = trimmed(port.text);
      }
    }
  }

  static std::string trimmed(const std::string& s) {
    const auto first = s.find_first_not_of(" \t\r\n");
    if (first == std::string::npos) return {};
    return s.substr(first, s.find_last_not_of(" \t\r\n") + 1 - first);
  }

  static std::string name_of(const XmlElement& e, const std::string& id) {
    const XmlAttribute* n = e.attribute("name");
    return n != nullptr ? n->value : id;
  }

  // The ports a built-in takes; anything else is an error.
  static void allow_only(const XmlElement& e, std::initializer_list<std::string_view> ports) {
    for (const XmlAttribute& a : e.attributes) {
      if (a.name == "name") continue;
      bool known = false;
      for (std::string_view p : ports)
        known = known || a.name == p;
      if (!known) fail(a.at, "<" + e.name + "> has no port '" + a.name + "'");
    }
  }

  static long long integer(const XmlElement& e, std::string_view port, bool required,
                           long long fallback) {
    const XmlAttribute* a = e.attribute(port);
    if (a == nullptr) {
      if (required) fail(e.at, "<" + e.name + "> needs the port '" + std::string(port) + "'");
      return fallback;
    }
    long long v = 0;
    const char* first = a->value.data();
    const char* last = first + a->value.size();
    const auto [ptr, ec] = std::from_chars(first, last, v);
    if (ec != std::errc() || ptr != last) {
      fail(a->at,
           "port '" + a->name + "' of <" + e.name + "> is not an integer: '" + a->value + "'");
    }
    return v;
  }

  void children_count(const XmlElement& e, bool decorator) const {
    if (decorator && e.children.size() != 1) {
      fail(e.at, "decorator <" + e.name + "> must have exactly one child");
    }
    if (!decorator && e.children.empty()) fail(e.at, "<" + e.name + "> must have children");
  }

  ControlNode& with_children(ControlNode& c, const XmlElement& e) {
    for (const XmlElement& child : e.children)
      c.add_child(node(child));
    return c;
  }

  Node& node(const XmlElement& e) {
    const std::string& tag = e.name;
    if (const auto u = unsupported().find(tag); u != unsupported().end()) fail(e.at, u->second);
    if (tag == "ReactiveSequence" || tag == "ReactiveFallback" || tag == "Sequence" ||
        tag == "Fallback") {
      allow_only(e, {});
      children_count(e, false);
      const std::string name = name_of(e, tag);
      if (tag == "ReactiveSequence") return with_children(tree_.create<Sequence>(name), e);
      if (tag == "Sequence") return with_children(tree_.create<SequenceWithMemory>(name), e);
      if (tag == "Fallback") return with_children(tree_.create<FallbackWithMemory>(name), e);
      if (is_ppa(e, name)) {
        auto& ppa = tree_.create<PpaFallback>(name);
        ppa.add_child(node(e.children[0]));
        for (const XmlElement& alternative : e.children[1].children)
          ppa.add_child(node(alternative));
        return ppa;
      }
      return with_children(tree_.create<Fallback>(name), e);
    }
    if (tag == "Parallel") {
      allow_only(e, {"success_count", "failure_count"});
      children_count(e, false);
      const auto n = static_cast<long long>(e.children.size());
      long long m = integer(e, "success_count", false, -1);
      if (m < 0) m = n;
      const long long f = integer(e, "failure_count", false, 1);
      if (m == 0 || m > n || f != n - m + 1) {
        fail(e.at, "pabt's Parallel fails when success_count can no longer be reached: with " +
                       std::to_string(n) + " children and success_count=" + std::to_string(m) +
                       ", failure_count must be " + std::to_string(n - m + 1));
      }
      return with_children(tree_.create<Parallel>(name_of(e, tag), static_cast<std::size_t>(m)), e);
    }
    if (tag == "Inverter" || tag == "ForceSuccess" || tag == "ForceFailure") {
      allow_only(e, {});
      children_count(e, true);
      const std::string name = name_of(e, tag);
      if (tag == "Inverter" && is_leaf(e.children.front())) {
        Leaf& l = leaf(e.children.front(), &e);
        if (l.model().negated) return l;  // the maker read the pair as a negated condition
        auto& inverter = tree_.create<Inverter>(name);
        inverter.add_child(l);
        return inverter;
      }
      if (tag == "Inverter") return with_children(tree_.create<Inverter>(name), e);
      if (tag == "ForceSuccess") return with_children(tree_.create<ForceSuccess>(name), e);
      return with_children(tree_.create<ForceFailure>(name), e);
    }
    if (tag == "Timeout") {
      allow_only(e, {"msec"});
      children_count(e, true);
      const long long ms = integer(e, "msec", true, 0);
      if (ms < 0) fail(e.attribute("msec")->at, "msec must not be negative");
      return with_children(tree_.create<Timeout>(name_of(e, tag), static_cast<double>(ms) / 1000.0),
                           e);
    }
    if (tag == "Repeat") {
      allow_only(e, {"num_cycles"});
      children_count(e, true);
      const long long n = integer(e, "num_cycles", true, 0);
      return with_children(tree_.create<Repeat>(name_of(e, tag), static_cast<int>(n)), e);
    }
    if (tag == kMaxTriesId) {
      allow_only(e, {kMaxTriesPort});
      children_count(e, true);
      const long long n = integer(e, kMaxTriesPort, true, 0);
      if (n < 0) fail(e.attribute(kMaxTriesPort)->at, "max_failures must not be negative");
      return with_children(tree_.create<MaxTries>(name_of(e, tag), static_cast<std::size_t>(n)), e);
    }
    if (tag == "Control" || tag == "Decorator") {
      fail(e.at, "<" + tag + " ID=...>: pabt has no custom control nodes or decorators");
    }
    return leaf(e);
  }

  // ReactiveFallback(condition, Fallback "<name> alternatives"(…)): what xml_export writes
  // for a PPA fallback. It ticks exactly as the PPA fallback does, so reading it as one only
  // lets the planner see the condition it expanded.
  static bool is_ppa(const XmlElement& e, const std::string& name) {
    if (e.children.size() != 2 || e.children[1].name != "Fallback") return false;
    const XmlAttribute* inner = e.children[1].attribute("name");
    return inner != nullptr && inner->value == name + std::string(kPpaAlternativesSuffix) &&
           !e.children[1].children.empty() && e.children[1].attributes.size() == 1;
  }

  // Whether `node` reads `e` as a leaf: no built-in control node or decorator is named so.
  static bool is_leaf(const XmlElement& e) {
    static const std::set<std::string, std::less<>> built_in = {"ReactiveSequence",
                                                                "ReactiveFallback",
                                                                "Sequence",
                                                                "Fallback",
                                                                "Parallel",
                                                                "Inverter",
                                                                "ForceSuccess",
                                                                "ForceFailure",
                                                                "Timeout",
                                                                "Repeat",
                                                                std::string(kMaxTriesId),
                                                                "Control",
                                                                "Decorator"};
    return built_in.count(e.name) == 0 && unsupported().count(e.name) == 0;
  }

  Leaf& leaf(const XmlElement& e, const XmlElement* inverter = nullptr) {
    std::string id = e.name;
    std::string declared_as;
    if (e.name == "Action" || e.name == "Condition") {
      const XmlAttribute* a = e.attribute("ID");
      if (a == nullptr) fail(e.at, "<" + e.name + "> needs an ID");
      id = a->value;
      declared_as = e.name;
    } else if (e.attribute("ID") != nullptr) {
      fail(e.attribute("ID")->at, "an ID attribute is not allowed in <" + e.name + ">");
    }
    if (!e.children.empty()) fail(e.children.front().at, "leaf <" + id + "> cannot have children");
    if (declared_as.empty()) {
      if (const auto d = declared_.find(id); d != declared_.end()) declared_as = d->second;
    }
    XmlLeaf l{e,
              id,
              name_of(e, id),
              declared_as,
              {},
              {id, {}},
              inverter,
              inverter != nullptr ? name_of(*inverter, "Inverter") : std::string()};
    for (const XmlAttribute& a : e.attributes) {
      if (a.name == "name" || a.name == "ID") continue;
      l.ports.push_back(&a);
      const auto type = port_types_.find({id, a.name});
      l.model.ports.push_back(
          {a.name, a.value, type == port_types_.end() ? std::string() : type->second});
    }
    return make_leaf_(l);
  }

  Tree& tree_;
  const XmlLeafMaker& make_leaf_;
  std::map<std::string, std::string> declared_;  // TreeNodesModel: ID → Action/Condition/...
  std::map<std::pair<std::string, std::string>, std::string> port_types_;  // (ID, port) → type
};

}  // namespace

Node& read_btcpp_xml(Tree& tree, std::string_view text, const XmlLeafMaker& make_leaf) {
  return Importer(tree, make_leaf).document(text);
}

}  // namespace pabt::bt
