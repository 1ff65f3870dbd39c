#include "planner/xml_subtree.hpp"

#include <map>
#include <optional>
#include <stdexcept>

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

// An action leaf of the file: where it is, its template and its arguments.
struct ActionLeaf {
  bt::XmlPosition at;
  std::string id;
  std::vector<std::string> args;
};

bool same_place(bt::XmlPosition a, bt::XmlPosition b) {
  return a.line == b.line && a.column == b.column;
}

bt::Node& read_xml_subtree(bt::Tree& tree, const Domain& domain, std::string_view text,
                           const ConditionMaker& make_condition) {
  std::vector<ActionLeaf> actions;
  // Checks a leaf against the domain: a condition's literal, or an action's arguments.
  const auto check = [&](const bt::XmlLeaf& leaf) -> std::optional<Literal> {
    if (const PredicateDef* def = domain.predicate(leaf.id)) {
      if (leaf.declared_as == "Action") {
        fail(leaf.element.at, "'" + leaf.id + "' is a predicate: a Condition, not an Action");
      }
      // Under an Inverter, the negated literal (`<Inverter><door_open .../></Inverter>`: `not
      // door_open(...)`), which the planner expands as such.
      return Literal{leaf.id, arguments(leaf, port_names(*def), "predicate '" + leaf.id + "'"),
                     leaf.inverter != nullptr};
    }
    if (const ActionTemplate* t = domain.action_template(leaf.id)) {
      if (leaf.declared_as == "Condition") {
        fail(leaf.element.at,
             "'" + leaf.id + "' is an action template: an Action, not a Condition");
      }
      std::vector<std::string> names;
      for (const Parameter& p : t->params)
        names.push_back(p.name);
      actions.push_back(
          {leaf.element.at, leaf.id, arguments(leaf, names, "action '" + leaf.id + "'")});
      return std::nullopt;
    }
    fail(leaf.element.at, "unknown node ID '" + leaf.id +
                              "': neither a predicate nor an action template of the domain, nor "
                              "a BT.CPP control node or decorator pabt runs");
  };

  // First every leaf is checked and the actions are listed; then the actions are bound, last
  // first: an action binds the places that its preconditions, written before it, name (a
  // Place binds `goal_zone#1` before the MoveTo that drives there needs its route).
  bt::Tree scratch;
  bt::read_btcpp_xml(scratch, text, [&](const bt::XmlLeaf& leaf) -> bt::Leaf& {
    check(leaf);
    return scratch.condition(leaf.name, [] { return false; });
  });
  std::vector<ActionInstance> bound(actions.size());
  for (std::size_t i = actions.size(); i-- > 0;) {
    Instances inst = domain.bind_action(actions[i].id, actions[i].args);
    if (inst.empty()) {
      fail(actions[i].at, "cannot bind action '" + actions[i].id + "' now: " + inst.why_not);
    }
    bound[i] = std::move(inst.found.front());
  }

  std::size_t next = 0;
  actions.clear();
  return bt::read_btcpp_xml(tree, text, [&](const bt::XmlLeaf& leaf) -> bt::Leaf& {
    if (std::optional<Literal> literal = check(leaf)) {
      // The file's name, readable as the author wrote it; the literal is what is checked.
      return make_condition(*literal, literal->negated ? leaf.inverter_name : leaf.name);
    }
    if (next >= bound.size() || !same_place(actions.back().at, leaf.element.at)) {
      throw std::logic_error("read_xml_subtree: the file's actions changed between passes");
    }
    const ActionInstance& inst = bound[next++];
    bt::Action& a = tree.adopt(inst.make_action(), leaf.name);
    tree.set_model(a, domain.action_model(inst));
    return a;
  });
}

}  // namespace pabt::planner
