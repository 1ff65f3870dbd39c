#include "btcpp_structure.hpp"

#include <cctype>
#include <map>
#include <set>
#include <vector>

#include "bt/xml_reader.hpp"
#include "tests/batch/xml_check.hpp"

namespace pabt::test {

namespace {

enum class Category { Control, Decorator, Leaf };

struct NodeModel {
  Category category = Category::Leaf;
  std::set<std::string> ports;
  std::set<std::string> required;  // ports without a default
};

// BT.CPP 4.10's built-in nodes that matter here, with their ports (name → has a default).
const std::map<std::string, NodeModel>& builtins() {
  static const std::map<std::string, NodeModel> m = {
      {"Sequence", {Category::Control, {}, {}}},
      {"SequenceWithMemory", {Category::Control, {}, {}}},
      {"ReactiveSequence", {Category::Control, {}, {}}},
      {"Fallback", {Category::Control, {}, {}}},
      {"ReactiveFallback", {Category::Control, {}, {}}},
      {"AsyncSequence", {Category::Control, {}, {}}},
      {"AsyncFallback", {Category::Control, {}, {}}},
      {"Parallel", {Category::Control, {"success_count", "failure_count"}, {}}},
      {"ParallelAll", {Category::Control, {"max_failures"}, {}}},
      {"IfThenElse", {Category::Control, {}, {}}},
      {"WhileDoElse", {Category::Control, {}, {}}},
      {"Inverter", {Category::Decorator, {}, {}}},
      {"ForceSuccess", {Category::Decorator, {}, {}}},
      {"ForceFailure", {Category::Decorator, {}, {}}},
      {"KeepRunningUntilFailure", {Category::Decorator, {}, {}}},
      {"Repeat", {Category::Decorator, {"num_cycles"}, {"num_cycles"}}},
      {"RetryUntilSuccessful", {Category::Decorator, {"num_attempts"}, {"num_attempts"}}},
      {"Timeout", {Category::Decorator, {"msec"}, {"msec"}}},
      {"Delay", {Category::Decorator, {"delay_msec"}, {"delay_msec"}}},
      {"RunOnce", {Category::Decorator, {"then_skip"}, {}}},
      {"AlwaysSuccess", {Category::Leaf, {}, {}}},
      {"AlwaysFailure", {Category::Leaf, {}, {}}},
      {"Sleep", {Category::Leaf, {"msec"}, {"msec"}}},
      {"Script", {Category::Leaf, {"code"}, {"code"}}},
      {"ScriptCondition", {Category::Leaf, {"code"}, {"code"}}},
  };
  return m;
}

const std::set<std::string>& scripting_attributes() {
  static const std::set<std::string> s = {"_skipIf",    "_successIf", "_failureIf", "_while",
                                          "_onSuccess", "_onFailure", "_post",      "_onHalted"};
  return s;
}

bool allowed_port_name(const std::string& n) {
  return !n.empty() && std::isalpha(static_cast<unsigned char>(n[0])) != 0 && n != "name" &&
         n != "ID";
}

class Checker {
 public:
  std::optional<std::string> run(const std::string& xml) {
    if (auto p = xml_problem(xml)) return "not well formed: " + *p;
    bt::XmlElement root;
    try {
      root = bt::read_xml(xml);
    } catch (const bt::XmlError& e) {
      return at(e.at, e.message);
    }
    if (root.name != "root") return at(root.at, "the root element is <" + root.name + ">");
    const bt::XmlAttribute* format = root.attribute("BTCPP_format");
    if (format == nullptr || format->value != "4") return at(root.at, "no BTCPP_format=\"4\"");
    for (const auto& a : root.attributes) {
      if (a.name != "BTCPP_format" && a.name != "main_tree_to_execute") {
        return at(a.at, "<root> has no attribute '" + a.name + "'");
      }
    }
    const bt::XmlElement* model = nullptr;
    std::vector<const bt::XmlElement*> trees;
    for (const auto& c : root.children) {
      if (c.name == "BehaviorTree") {
        if (model != nullptr) return at(c.at, "a <BehaviorTree> after <TreeNodesModel>");
        trees.push_back(&c);
      } else if (c.name == "TreeNodesModel") {
        if (model != nullptr) return at(c.at, "a second <TreeNodesModel>");
        model = &c;
      } else if (c.name != "include") {
        return at(c.at, "<" + c.name + "> in <root>");
      }
    }
    if (trees.empty()) return at(root.at, "no <BehaviorTree>");
    if (model == nullptr) return at(root.at, "no <TreeNodesModel>");
    if (auto p = read_model(*model)) return p;
    std::set<std::string> ids;
    for (const auto* t : trees) {
      const bt::XmlAttribute* id = t->attribute("ID");
      if (id == nullptr) return at(t->at, "a <BehaviorTree> without ID");
      if (models_.contains(id->value) || builtins().contains(id->value)) {
        return at(t->at, "the tree ID '" + id->value + "' is a node's");
      }
      ids.insert(id->value);
      if (t->children.size() != 1) return at(t->at, "a <BehaviorTree> needs exactly one child");
    }
    const bt::XmlAttribute* main = root.attribute("main_tree_to_execute");
    if (main == nullptr && trees.size() > 1) return at(root.at, "no main_tree_to_execute");
    if (main != nullptr && !ids.contains(main->value)) {
      return at(main->at, "main_tree_to_execute names no tree");
    }
    for (const auto* t : trees) {
      if (auto p = node(t->children.front())) return p;
    }
    return std::nullopt;
  }

 private:
  static std::string at(bt::XmlPosition p, const std::string& what) {
    return "line " + std::to_string(p.line) + ":" + std::to_string(p.column) + ": " + what;
  }

  std::optional<std::string> read_model(const bt::XmlElement& model) {
    for (const auto& e : model.children) {
      Category c = Category::Leaf;
      if (e.name == "Control") {
        c = Category::Control;
      } else if (e.name == "Decorator") {
        c = Category::Decorator;
      } else if (e.name != "Action" && e.name != "Condition") {
        return at(e.at, "<" + e.name + "> in <TreeNodesModel>");
      }
      const bt::XmlAttribute* id = e.attribute("ID");
      if (id == nullptr) return at(e.at, "a model entry without ID");
      if (builtins().contains(id->value)) {
        return at(e.at, "the model redeclares the built-in '" + id->value + "'");
      }
      if (models_.contains(id->value)) return at(e.at, "'" + id->value + "' declared twice");
      NodeModel m{c, {}, {}};
      for (const auto& p : e.children) {
        if (p.name == "description" || p.name == "MetadataFields") continue;
        if (p.name != "input_port" && p.name != "output_port" && p.name != "inout_port") {
          return at(p.at, "<" + p.name + "> in a model entry");
        }
        const bt::XmlAttribute* n = p.attribute("name");
        if (n == nullptr || !allowed_port_name(n->value)) {
          return at(p.at, "a port without an allowed name");
        }
        m.ports.insert(n->value);
        if (p.name == "input_port" && p.attribute("default") == nullptr)
          m.required.insert(n->value);
      }
      models_.emplace(id->value, std::move(m));
    }
    return std::nullopt;
  }

  std::optional<std::string> node(const bt::XmlElement& e) {
    static const std::set<std::string> explicit_form = {"Action", "Condition", "Control",
                                                        "Decorator", "SubTree"};
    if (explicit_form.contains(e.name)) {
      return at(e.at, "<" + e.name + " ID=...> is the explicit form: BT.CPP wants <ID .../>");
    }
    const NodeModel* m = nullptr;
    if (const auto b = builtins().find(e.name); b != builtins().end()) m = &b->second;
    if (const auto d = models_.find(e.name); d != models_.end()) m = &d->second;
    if (m == nullptr) return at(e.at, "'" + e.name + "' is neither built in nor in the model");
    for (const auto& a : e.attributes) {
      if (a.name == "name" || scripting_attributes().contains(a.name)) continue;
      if (a.name == "ID") return at(a.at, "an ID attribute in the compact form");
      if (!allowed_port_name(a.name)) return at(a.at, "'" + a.name + "' is not a port name");
      if (!m->ports.contains(a.name))
        return at(a.at, "<" + e.name + "> has no port '" + a.name + "'");
    }
    for (const auto& r : m->required) {
      if (e.attribute(r) == nullptr) return at(e.at, "<" + e.name + "> lacks its port '" + r + "'");
    }
    const std::size_t n = e.children.size();
    if (m->category == Category::Control && n == 0)
      return at(e.at, "a control node without children");
    if (m->category == Category::Decorator && n != 1)
      return at(e.at, "a decorator needs one child");
    if (m->category == Category::Leaf && n != 0) return at(e.at, "a leaf with children");
    for (const auto& c : e.children) {
      if (auto p = node(c)) return p;
    }
    return std::nullopt;
  }

  std::map<std::string, NodeModel> models_;
};

}  // namespace

std::optional<std::string> btcpp_structure_problem(const std::string& xml) {
  return Checker().run(xml);
}

}  // namespace pabt::test
