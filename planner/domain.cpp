#include "planner/domain.hpp"

#include <algorithm>
#include <stdexcept>

#include "planner/effects.hpp"

namespace pabt::planner {

void Domain::add_predicate(PredicateDef predicate) {
  if (predicate.name.empty()) throw std::invalid_argument("a predicate needs a name");
  // A predicate without its closure would fail only when a condition of it is first ticked.
  if (!predicate.bind) {
    throw std::invalid_argument("predicate '" + predicate.name +
                                "' has no bind: give the closure that evaluates its literals");
  }
  std::string name = predicate.name;
  predicates_.insert_or_assign(std::move(name), std::move(predicate));
}

void Domain::add_template(ActionTemplate action_template) {
  if (action_template.name.empty()) throw std::invalid_argument("an action template needs a name");
  if (!action_template.instantiate) {
    throw std::invalid_argument("action template '" + action_template.name +
                                "' has no instantiate: give the function that returns its "
                                "instances for a goal");
  }
  std::vector<std::string>& achieves = action_template.achieves;
  const bool derived = achieves.empty();
  for (const Literal& add : action_template.adds) {
    const bool listed =
        std::find(achieves.begin(), achieves.end(), add.predicate) != achieves.end();
    if (listed) continue;
    if (!derived) {
      throw std::invalid_argument("action template '" + action_template.name + "' adds " +
                                  add.to_string() + " but its achieves leaves out '" +
                                  add.predicate + "'");
    }
    achieves.push_back(add.predicate);
  }
  if (achieves.empty()) {
    throw std::invalid_argument("action template '" + action_template.name +
                                "' achieves nothing: give its adds (holding(arm, object)), or "
                                "list the predicates its instances add in achieves");
  }
  templates_.push_back(std::move(action_template));
}

const PredicateDef* Domain::predicate(std::string_view name) const {
  const auto it = predicates_.find(name);
  return it == predicates_.end() ? nullptr : &it->second;
}

std::vector<std::string> Domain::predicate_names() const {
  std::vector<std::string> names;
  for (const auto& [name, def] : predicates_)
    names.push_back(name);
  return names;
}

std::function<bool()> Domain::bind(const Literal& literal) const {
  const PredicateDef* def = predicate(literal.predicate);
  if (def == nullptr) throw std::invalid_argument("unknown predicate '" + literal.predicate + "'");
  if (def->param_types.size() != literal.args.size()) {
    throw std::invalid_argument(
        "'" + literal.predicate + "' takes " + std::to_string(def->param_types.size()) +
        " argument(s), " + literal.to_string() + " has " + std::to_string(literal.args.size()));
  }
  if (!literal.negated) return def->bind(literal);
  return [positive = def->bind(literal.positive())] { return !positive(); };
}

Instances Domain::achievers(const Literal& goal) const {
  std::vector<ActionInstance> found;
  std::vector<std::string> reasons;
  bool any_template = false;
  for (const ActionTemplate& t : templates_) {
    if (std::find(t.achieves.begin(), t.achieves.end(), goal.achieves_key()) == t.achieves.end()) {
      continue;
    }
    any_template = true;
    Instances instances = t.instantiate(goal);
    for (auto& inst : instances.found) {
      if (makes_true(inst.adds, inst.deletes, goal)) found.push_back(std::move(inst));
    }
    if (instances.empty() && !instances.why_not.empty())
      reasons.push_back(t.name + ": " + instances.why_not);
  }
  std::stable_sort(
      found.begin(), found.end(),
      [](const ActionInstance& a, const ActionInstance& b) { return a.cost < b.cost; });
  if (!found.empty()) return found;
  if (!any_template)
    return Instances::none("no action template achieves '" + goal.achieves_key() + "'");
  if (reasons.empty()) {
    return Instances::none("no instance of the templates achieving '" + goal.achieves_key() +
                           "' applies");
  }
  std::string why_not;
  for (const auto& r : reasons)
    why_not += (why_not.empty() ? "" : "; ") + r;
  return Instances::none(why_not);
}

std::vector<std::string> port_names(const PredicateDef& predicate) {
  const auto& types = predicate.param_types;
  std::vector<std::string> names;
  for (std::size_t i = 0; i < types.size(); ++i) {
    const auto repeats = std::count(types.begin(), types.end(), types[i]);
    if (repeats == 1) {
      names.push_back(types[i]);
      continue;
    }
    const auto nth =
        std::count(types.begin(), types.begin() + static_cast<std::ptrdiff_t>(i), types[i]);
    names.push_back(types[i] + std::to_string(nth + 1));
  }
  return names;
}

const ActionTemplate* Domain::action_template(std::string_view name) const {
  for (const ActionTemplate& t : templates_) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

bt::LeafModel Domain::condition_model(const Literal& literal) const {
  // A negated condition is its predicate's leaf, negated: `<Inverter><door_open .../></Inverter>`
  // in BT.CPP XML, where a leaf named `not_door_open` would be a predicate of its own.
  bt::LeafModel model{literal.predicate, {}, literal.negated};
  const PredicateDef* def = predicate(literal.predicate);
  if (def == nullptr || def->param_types.size() != literal.args.size()) return model;
  const std::vector<std::string> names = port_names(*def);
  for (std::size_t i = 0; i < names.size(); ++i)
    model.ports.push_back({names[i], literal.args[i], def->param_types[i]});
  return model;
}

bt::LeafModel Domain::action_model(const ActionInstance& instance) const {
  bt::LeafModel model{instance.template_name, {}};
  const ActionTemplate* t = action_template(instance.template_name);
  if (t == nullptr || t->params.size() != instance.args.size()) return model;
  for (std::size_t i = 0; i < t->params.size(); ++i)
    model.ports.push_back({t->params[i].name, instance.args[i], t->params[i].type});
  return model;
}

Instances Domain::bind_action(const std::string& template_name,
                              const std::vector<std::string>& args) const {
  const ActionTemplate* t = action_template(template_name);
  if (t == nullptr) return Instances::none("no action template '" + template_name + "'");
  if (t->params.size() != args.size() || t->adds.empty()) {
    return Instances::none("template '" + template_name + "' cannot be bound from arguments");
  }
  const Literal& through = t->adds.front();
  Literal goal{through.predicate, {}};
  for (const std::string& name : through.args) {
    for (std::size_t i = 0; i < t->params.size(); ++i) {
      if (t->params[i].name == name) goal.args.push_back(args[i]);
    }
  }
  if (goal.args.size() != through.args.size()) {
    return Instances::none("template '" + template_name + "' cannot be bound from arguments: " +
                           through.to_string() + " names more than its parameters");
  }
  Instances instances = t->instantiate(goal);
  for (ActionInstance& inst : instances.found) {
    if (inst.args == args) return {{std::move(inst)}};
  }
  return Instances::none("no " + template_name + " achieves " + goal.to_string() +
                         " with these arguments" +
                         (instances.why_not.empty() ? std::string() : ": " + instances.why_not));
}

}  // namespace pabt::planner
