#include "planner/plan_tree.hpp"

#include "bt/fallback.hpp"
#include "bt/ppa_fallback.hpp"
#include "planner/literal_condition.hpp"

namespace pabt::planner {

bt::SequenceWithMemory& build_plan_tree(bt::Tree& tree, const Domain& domain,
                                        const std::vector<PlanStep>& steps, const std::string& name,
                                        const LiteralBinder& bind) {
  auto condition = [&](const Literal& l) -> bt::Node& {
    auto& c = tree.adopt(std::make_unique<LiteralCondition>(l, bind ? bind(l) : domain.bind(l)),
                         l.to_string());
    tree.set_model(c, domain.condition_model(l));
    return c;
  };
  auto& plan = tree.create<bt::SequenceWithMemory>(name);
  for (const PlanStep& step : steps) {
    const ActionInstance& inst = step.instance;
    auto& seq = tree.create<bt::SequenceWithMemory>(
        "step " + std::to_string(plan.child_count() + 1) + ": " + inst.name);
    for (const Literal& pre : inst.preconditions)
      seq.add_child(condition(pre));
    // A disjunctive precondition is checked as PA-BT's tree checks it, a Fallback of its
    // alternatives: the plan chose one, but any that holds lets the action run.
    for (const Condition& pre : inst.any_of_preconditions) {
      if (!pre.is_disjunction()) {
        seq.add_child(condition(pre.first()));
        continue;
      }
      auto& any = tree.create<bt::Fallback>(pre.to_string());
      for (const Literal& l : pre.any_of)
        any.add_child(condition(l));
      seq.add_child(any);
    }
    bt::Action& action = tree.adopt(inst.make_action(), inst.name);
    tree.set_model(action, domain.action_model(inst));
    if (inst.adds.empty()) {  // nothing to judge it by but its own result
      seq.add_child(action);
      plan.add_child(seq);
      continue;
    }
    auto& done = tree.create<bt::PpaFallback>("done: " + inst.name);
    if (inst.adds.size() == 1) {
      done.add_child(condition(inst.adds.front()));
    } else {
      auto& effects = tree.create<bt::Sequence>("effects of " + inst.name);
      for (const Literal& add : inst.adds)
        effects.add_child(condition(add));
      done.add_child(effects);
    }
    done.add_child(action);
    seq.add_child(done);
    plan.add_child(seq);
  }
  return plan;
}

}  // namespace pabt::planner
