#include "planner/xml_subtree.hpp"

#include <map>

#include "bt/xml_import.hpp"

namespace pabt::planner {

namespace {

[[noreturn]] void fail(bt::XmlPosition at, std::string message) {
  throw bt::XmlError{at, std::move(message)};
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names)
    out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

// The leaf's port values in the order of `names`; every port known, every name given.
std::vector<std::string> arguments(const bt::XmlLeaf& leaf, const std::vector<std::string>& names,
                                   const std::string& what) {
  std::map<std::string, std::string> given;
  for (const bt::XmlAttribute* p : leaf.ports) {
    if (std::find(names.begin(), names.end(), p->name) == names.end()) {
      fail(p->at, what + " has no port '" + p->name + "' (its ports: " + joined(names) + ")");
    }
    given[p->name] = p->value;
  }
  std::vector<std::string> args;
  for (const std::string& n : names) {
    const auto it = given.find(n);
    if (it == given.end()) fail(leaf.element.at, what + " needs the port '" + n + "'");
    if (it->second.empty()) fail(leaf.element.at, "port '" + n + "' of " + what + " is empty");
    args.push_back(it->second);
  }
  return args;
}

}  // namespace

bt::Node& read_xml_subtree(bt::Tree& tree, const Domain& domain, std::string_view text,
                           const ConditionMaker& make_condition) {
  const auto make_leaf = [&](const bt::XmlLeaf& leaf) -> bt::Leaf& {
    if (const PredicateDef* def = domain.predicate(leaf.id)) {
      if (leaf.declared_as == "Action") {
        fail(leaf.element.at, "'" + leaf.id + "' is a predicate: a Condition, not an Action");
      }
      const Literal literal{leaf.id,
                            arguments(leaf, port_names(*def), "predicate '" + leaf.id + "'")};
      // The file's name, readable as the author wrote it; the literal is what is checked.
      return make_condition(literal, leaf.name);
    }
    if (const ActionTemplate* t = domain.action_template(leaf.id)) {
      if (leaf.declared_as == "Condition") {
        fail(leaf.element.at,
             "'" + leaf.id + "' is an action template: an Action, not a Condition");
      }
      std::vector<std::string> names;
      for (const Parameter& p : t->params)
        names.push_back(p.name);
      const std::vector<std::string> args = arguments(leaf, names, "action '" + leaf.id + "'");
      std::string why_not;
      std::optional<ActionInstance> inst = domain.bind_action(leaf.id, args, why_not);
      if (!inst) fail(leaf.element.at, "cannot bind action '" + leaf.id + "' now: " + why_not);
      bt::Action& a = tree.adopt(inst->make_action(), leaf.name);
      tree.set_model(a, domain.action_model(*inst));
      return a;
    }
    fail(leaf.element.at, "unknown node ID '" + leaf.id +
                              "': neither a predicate nor an action template of the domain, nor "
                              "a BT.CPP control node or decorator pabt runs");
  };
  return bt::read_btcpp_xml(tree, text, make_leaf);
}

}  // namespace pabt::planner
