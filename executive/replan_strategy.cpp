#include "executive/replan_strategy.hpp"

#include <algorithm>

#include "bt/sequence.hpp"
#include "executive/scenario_loader.hpp"
#include "planner/literal_condition.hpp"
#include "planner/plan_tree.hpp"

namespace pabt::executive {

namespace {

planner::SearchOptions search_options(const RunSession& run, const ReplanOptions& o) {
  planner::SearchOptions so;
  so.heuristic = o.heuristic;
  so.weight = o.weight;
  so.limits.max_instantiations = run.scenario.limits.max_expansions;
  so.limits.max_expanded_nodes = o.max_search_nodes;
  so.limits.max_cpu_seconds = o.max_search_cpu_seconds;
  return so;
}

}  // namespace

ReplanStrategy::ReplanStrategy(RunSession& run, const ReplanOptions& options)
    : run_(run),
      planner_(run.domain,
               [&] {
                 planner::SearchOptions so = search_options(run, options);
                 so.extra_cost = [this](const planner::ActionInstance& a) {
                   const auto it = failures_.find(a.name);
                   return it == failures_.end() ? 0.0 : kFailurePenalty * it->second;
                 };
                 return so;
               }()),
      max_plans_(std::max<std::size_t>(1, run.scenario.limits.max_expansions)),
      max_breaks_without_progress_(run.scenario.limits.max_retries_per_action) {
  if (run.scenario.tree) {
    // A hand-written subtree is for PA-BT to grow; the baseline plans from scratch.
    throw ScenarioError(run.scenario.tree->mark,
                        "tree: is read by the PA-BT executive only; the replanning baseline "
                        "plans every step itself");
  }
  for (const SafetySpec& sf : run.scenario.safety) {
    safety_.push_back(sf.literal);
  }
  run.tree.set_root(run.tree.create<bt::SequenceWithMemory>("no plan yet"));
}

std::optional<Outcome> ReplanStrategy::before_tick() {
  std::optional<Outcome> outcome;
  if (pending_) replan(outcome);
  return outcome;
}

bool ReplanStrategy::done(bt::Status status) {
  return status == bt::Status::Running || (status == bt::Status::Success && run_.goals_hold());
}

bt::Status ReplanStrategy::after_tick(bt::Status s, std::optional<Outcome>& outcome) {
  if (done(s)) return s;
  plan_broke(s, outcome);
  if (outcome || !replan(outcome)) return s;
  // Like PA-BT after an expansion: the new tree is ticked at once, at the same time.
  s = run_.tick();
  if (!done(s)) plan_broke(s, outcome);  // replaced before the next tick
  return s;
}

ReplanStrategy::Break ReplanStrategy::why_broken(bt::Status status) {
  if (status == bt::Status::Success) {
    const auto goal = run_.first_unmet_goal();
    if (safety_only_) return {"the safety conditions hold again: back to the task", goal};
    return {"the plan is done, but " + (goal ? goal->to_string() : std::string("a goal")) +
                " does not hold",
            goal};
  }
  for (const bt::Node* m : monitors_) {
    if (m->status() == bt::Status::Failure) {
      return {"safety condition " + std::string(m->name()) + " does not hold",
              planner::parse_literal(m->name())};
    }
  }
  for (std::size_t i = 0; i < steps_.size(); ++i) {
    if (steps_[i]->status() != bt::Status::Failure) continue;
    const std::string step(steps_[i]->name());
    for (const bt::Node* child : steps_[i]->children()) {
      if (child->status() != bt::Status::Failure) continue;
      // A precondition: a condition, or a disjunction's Fallback of conditions.
      if (child->kind() == bt::NodeKind::Condition || child->kind() == bt::NodeKind::Fallback) {
        return {step + ": precondition " + std::string(child->name()) + " is false", purposes_[i]};
      }
      // The action: the step's last child, or the last child of the PPA over its effects.
      const bt::Node* action = child;
      while (!action->children().empty())
        action = action->children().back();
      std::string why;
      for (auto a = run_.report.actions.rbegin(); a != run_.report.actions.rend(); ++a) {
        if (a->kind == ActionEvent::Kind::Failed && a->action == action->name()) {
          why = a->reason;
          break;
        }
      }
      return {step + ", failed" + (why.empty() ? "" : ": " + why), purposes_[i]};
    }
  }
  return {"the plan failed", std::nullopt};
}

void ReplanStrategy::plan_broke(bt::Status status, std::optional<Outcome>& outcome) {
  const Break b = why_broken(status);
  bool progress = status == bt::Status::Success;
  for (std::size_t i = actions_at_plan_start_; i < run_.report.actions.size(); ++i) {
    const ActionEvent& a = run_.report.actions[i];
    if (a.kind == ActionEvent::Kind::Succeeded || a.goal_achieved) progress = true;
    if (a.kind == ActionEvent::Kind::Failed) ++failures_[a.action];
  }
  breaks_without_progress_ = progress ? 0 : breaks_without_progress_ + 1;
  pending_ = b.reason;
  if (breaks_without_progress_ > max_breaks_without_progress_) {
    const auto goal = b.purpose ? b.purpose : run_.first_unmet_goal();
    end_unachievable(goal.value_or(planner::Literal{"goal", {}}),
                     std::to_string(breaks_without_progress_) +
                         " plans in a row broke before completing a step; the last: " + b.reason,
                     outcome);
  }
}

void ReplanStrategy::end_unachievable(const planner::Literal& condition, const std::string& reason,
                                      std::optional<Outcome>& outcome) {
  planner::RefineResult r;
  r.kind = planner::RefineResult::Kind::Unachievable;
  r.condition = condition;
  r.reason = reason;
  run_.trace.refinement(run_.now(), r);
  run_.report.unachievable_condition = condition;
  run_.report.unachievable_reason = reason;
  outcome = Outcome::Unachievable;
}

bool ReplanStrategy::replan(std::optional<Outcome>& outcome) {
  const std::string reason = pending_.value_or("the plan is broken");
  pending_.reset();
  const double now = run_.now();
  // Safety first, as in PA-BT's tree, where nothing is ticked while a safety condition
  // fails but the subtree that restores it: while one fails, the plan restores the safety
  // conditions only; the task is planned for again once they hold.
  std::vector<planner::Condition> goals;
  bool safe = true;
  for (const planner::Literal& s : safety_) {
    goals.push_back(s);
    safe = safe && run_.domain.bind(s)();
  }
  if (safe) {
    for (const planner::Condition& g : run_.current_goals())
      goals.push_back(g);
  }
  safety_only_ = !safe;
  if (run_.report.plans.size() >= max_plans_) {
    const auto goal = run_.first_unmet_goal();
    end_unachievable(
        goal.value_or(goals.empty() ? planner::Literal{"goal", {}} : goals.front().first()),
        "plan limit reached (" + std::to_string(max_plans_) + " plans)", outcome);
    return false;
  }

  const planner::SequencePlan plan =
      run_.planning.planner_call([&] { return planner_.plan(goals); });
  stats_.expansions += plan.instantiations;
  stats_.cpu_seconds += plan.cpu_seconds;

  PlanRecord record;
  record.time = now;
  record.reason = reason;
  record.found = plan.found;
  for (const planner::PlanStep& s : plan.steps)
    record.steps.push_back(s.instance.name);
  record.cost = plan.cost;
  record.failed_goal = plan.failed_goal;
  record.failure = plan.reason;
  record.instantiations = plan.instantiations;
  record.expanded_nodes = plan.expanded_nodes;
  record.generated_nodes = plan.generated_nodes;
  record.cpu_seconds = plan.cpu_seconds;
  run_.report.plans.push_back(record);
  if (!plan.found) {
    // What blocks is named, as PA-BT names it: the route, not the goal above it.
    end_unachievable(plan.blocked_at.value_or(plan.failed_goal), plan.reason, outcome);
    return false;
  }

  const std::size_t number = ++run_.report.full_plans;
  run_.trace.plan(number, record);
  run_.tree.set_root(compile(plan, number));  // halts what still ran of the old plan
  actions_at_plan_start_ = run_.report.actions.size();
  const std::string what = "plan " + std::to_string(number);
  run_.snapshot(what, run_.scenario.name + " at " + std::to_string(now) + " s: " + what + " (" +
                          reason + ")");
  return true;
}

bt::Node& ReplanStrategy::compile(const planner::SequencePlan& plan, std::size_t number) {
  bt::Tree& tree = run_.tree;
  const std::string name = "plan " + std::to_string(number);
  auto& steps = planner::build_plan_tree(tree, run_.domain, plan.steps, name);
  steps_.assign(steps.children().begin(), steps.children().end());
  purposes_.clear();
  for (const planner::PlanStep& s : plan.steps)
    purposes_.push_back(s.purpose);
  monitors_.clear();
  for (const planner::Literal& s : safety_) {
    if (!run_.domain.bind(s)()) continue;  // the plan achieves it first: nothing to monitor yet
    auto& c = tree.adopt(std::make_unique<planner::LiteralCondition>(s, run_.domain.bind(s)),
                         s.to_string());
    tree.set_model(c, run_.domain.condition_model(s));
    monitors_.push_back(&c);
  }
  if (monitors_.empty()) return steps;
  auto& root = tree.create<bt::Sequence>("safety, then " + name);
  for (bt::Node* m : monitors_)
    root.add_child(*m);
  root.add_child(steps);
  return root;
}

void ReplanStrategy::finish(RunReport& report) {
  report.planner = stats_;
}

}  // namespace pabt::executive
