#include "planner/pabt_planner.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

#include "bt/fallback.hpp"
#include "bt/ppa_fallback.hpp"
#include "planner/planned_action.hpp"

namespace pabt::planner {

/// Remembers what failed in the most recent tick: the planner's conditions (candidates for
/// expansion) and the actions (candidates for resampling), in tick order.
class PabtPlanner::FailureRecorder final : public bt::TickObserver {
 public:
  explicit FailureRecorder(const bt::Tree& tree) : tree_(tree) {}

  void on_tick(const bt::Node& node, bt::Status result) override {
    start_new_tick_if_needed();
    if (result != bt::Status::Failure) return;
    if (node.kind() == bt::NodeKind::Condition) {
      if (auto* c = dynamic_cast<const LiteralCondition*>(&node)) {
        conditions.push_back(const_cast<LiteralCondition*>(c));
      }
    } else if (node.kind() == bt::NodeKind::Action) {
      actions.push_back(node.id());
    }
  }

  void clear() {
    conditions.clear();
    actions.clear();
  }

  std::vector<LiteralCondition*> conditions;
  std::vector<bt::NodeId> actions;

 private:
  void start_new_tick_if_needed() {
    if (tree_.tick_count() != tick_) {
      tick_ = tree_.tick_count();
      clear();
    }
  }
  const bt::Tree& tree_;
  std::uint64_t tick_ = 0;
};

namespace {

// A condition that is already the condition of a PPA subtree has been expanded.
bool is_expanded_node(const bt::Node& n) {
  const auto* p = dynamic_cast<const bt::PpaFallback*>(n.parent());
  return p != nullptr && p->condition() == &n;
}

// The action of the alternative `Sequence(pre…, action)` that `n` is a precondition of, when it
// has continuous parameters to re-draw; nullptr otherwise.
PlannedAction* action_of_precondition(const bt::Node& n) {
  const auto* sequence = dynamic_cast<const bt::ControlNode*>(n.parent());
  if (sequence == nullptr || sequence->kind() != bt::NodeKind::Sequence) return nullptr;
  if (dynamic_cast<const bt::PpaFallback*>(sequence->parent()) == nullptr) return nullptr;
  const std::size_t count = sequence->child_count();
  if (count < 2 || &sequence->child(count - 1) == &n) return nullptr;
  return dynamic_cast<PlannedAction*>(&sequence->child(count - 1));
}

}  // namespace

PabtPlanner::PabtPlanner(bt::Tree& tree, const Domain& domain, PlannerLimits limits)
    : tree_(tree),
      domain_(domain),
      limits_(limits),
      recorder_(std::make_unique<FailureRecorder>(tree)) {
  tree_.add_observer(*recorder_);
}

PabtPlanner::~PabtPlanner() {
  tree_.remove_observer(*recorder_);
}

LiteralCondition& PabtPlanner::make_condition(const Literal& literal, std::string_view name) {
  const std::string text = name.empty() ? literal.to_string() : std::string(name);
  auto& c = tree_.adopt(std::make_unique<LiteralCondition>(literal, domain_.bind(literal)), text);
  tree_.set_model(c, domain_.condition_model(literal));
  literals_.add(c);
  return c;
}

bt::Node& PabtPlanner::make_condition_node(const Condition& condition) {
  if (!condition.is_disjunction()) return make_condition(condition.first());
  auto& fallback = tree_.create<bt::Fallback>(condition.to_string());
  for (const Literal& l : condition.any_of)
    fallback.add_child(make_condition(l));
  literals_.add_disjunction(fallback);  // conflict checks read it as one condition
  return fallback;
}

bt::Sequence& PabtPlanner::initialize(const std::vector<Condition>& goals,
                                      const std::vector<bt::Node*>& safety) {
  auto& root = tree_.create<bt::Sequence>("goals");
  for (bt::Node* s : safety) {
    root.add_child(*s);
    mark_expanded(*s);
  }
  for (const Condition& g : goals)
    root.add_child(make_condition_node(g));
  safety_count_ = safety.size();
  tree_.set_root(root);
  tree_nodes_ = tree_.size();
  return root;
}

bt::Node& PabtPlanner::add_goal(const Condition& goal, const std::optional<Literal>& unless) {
  auto* root = dynamic_cast<bt::ControlNode*>(tree_.root());
  if (root == nullptr) throw std::logic_error("PabtPlanner::add_goal before initialize");
  bt::Node* node = &make_condition_node(goal);
  if (goal.is_disjunction()) tree_nodes_ += goal.any_of.size();  // the fallback's conditions
  if (unless) {
    // Unlike a hoisted precondition's guard (make_guard), this one is not marked in
    // `literals_`: conflict checks do not see such goals (as before guards existed). Marking it
    // would make them protect the goal, a change of its own: in warehouse seed 28 the robot
    // then hoists "clear the way to the bin" ahead of the goal of the cube in the way, and
    // drives back and forth between the bin and the parcel it had put down.
    bt::ControlNode& guard = make_unless(*unless);
    guard.add_child(*node);
    node = &guard;
  }
  root->add_child(*node);
  ++tree_nodes_;
  return *node;
}

bt::ControlNode& PabtPlanner::make_unless(const Literal& literal) {
  auto& condition = make_condition(literal);
  guards_.insert(condition.id());  // a guard's condition is never expanded
  tree_nodes_ += 2;
  return tree_.create<bt::Fallback>("unless " + literal.to_string(), {&condition});
}

bt::ControlNode& PabtPlanner::make_guard(const Literal& served) {
  bt::ControlNode& guard = make_unless(served);
  literals_.add_guard(guard);
  return guard;
}

void PabtPlanner::mark_expanded(const bt::Node& subtree) {
  // In a hand-written subtree, `Fallback(condition, how to achieve it…)` is the author's
  // expansion of the condition (a PPA fallback is one too): growing the condition again would
  // put the planner's achievers beside the author's. What the author's alternatives need is
  // expanded as usual.
  const bt::Node* parent = subtree.parent();
  const bool achieved_by_fallback =
      parent != nullptr && parent->children().size() > 1 &&
      parent->children().front() == &subtree &&
      (parent->kind() == bt::NodeKind::PpaFallback || parent->kind() == bt::NodeKind::Fallback ||
       parent->kind() == bt::NodeKind::FallbackWithMemory);
  if (achieved_by_fallback) {
    if (const auto* c = dynamic_cast<const LiteralCondition*>(&subtree)) {
      expanded_literals_.insert(c->literal());
    }
  }
  for (const bt::Node* child : subtree.children())
    mark_expanded(*child);
}

std::size_t PabtPlanner::ppa_depth(const bt::Node& n) const {
  std::size_t depth = 0;
  for (const bt::Node* a = n.parent(); a != nullptr; a = a->parent()) {
    if (a->kind() == bt::NodeKind::PpaFallback) ++depth;
  }
  // A condition that is child 0 of a PPA *is* that PPA's condition: not one level deeper.
  if (is_expanded_node(n)) --depth;
  return depth;
}

std::vector<PabtPlanner::Candidate> PabtPlanner::failed_candidates() const {
  std::vector<Candidate> out;
  std::size_t order = 0;
  for (LiteralCondition* c : recorder_->conditions) {
    if (!tree_.is_attached(*c) || guards_.count(c->id()) != 0) continue;
    out.push_back({c, ppa_depth(*c), order++});
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Candidate& a, const Candidate& b) { return a.depth < b.depth; });
  return out;
}

std::vector<bt::NodeId> PabtPlanner::path_to(const bt::Node& n) const {
  std::vector<bt::NodeId> path;
  for (const bt::Node* a = &n; a != nullptr; a = a->parent())
    path.push_back(a->id());
  std::reverse(path.begin(), path.end());
  return path;
}

ExpansionReport PabtPlanner::expand(LiteralCondition& condition, std::size_t depth,
                                    std::vector<ActionInstance> instances, bool duplicate,
                                    const Stopwatch& sw) {
  ExpansionReport report;
  report.condition = condition.literal();
  report.condition_node = condition.id();
  report.depth = depth;
  report.duplicate = duplicate;

  const bt::Tree::Slot slot = tree_.detach(condition);
  auto& ppa = tree_.create<bt::PpaFallback>(condition.literal().to_string());
  ppa.add_child(condition);
  tree_.attach(ppa, slot);
  ++tree_nodes_;
  add_alternatives(ppa, std::move(instances), report, sw);
  return report;
}

void PabtPlanner::add_alternatives(bt::PpaFallback& ppa, std::vector<ActionInstance> instances,
                                   ExpansionReport& report, const Stopwatch& sw) {
  report.subtree = ppa.id();
  std::vector<ActionEffects> effects;
  for (ActionInstance& inst : instances) {
    auto& alternative = tree_.create<bt::Sequence>(inst.name);
    for (const Literal& pre : inst.preconditions)
      alternative.add_child(make_condition(pre));
    for (const Condition& pre : inst.any_of_preconditions) {
      alternative.add_child(make_condition_node(pre));
      tree_nodes_ += pre.is_disjunction() ? 1 + pre.any_of.size() : 1;
    }
    bt::Action& action = tree_.adopt(inst.make_action(), inst.name);
    tree_.set_model(action, domain_.action_model(inst));
    alternative.add_child(action);
    tree_.attach(alternative, bt::Tree::Slot{&ppa, ppa.child_count()});
    tree_nodes_ += 2 + inst.preconditions.size();  // sequence, preconditions, action
    report.alternatives.push_back(inst.name);
    effects.push_back({inst.name, inst.adds, inst.deletes});
  }
  auto& kept = effects_[ppa.id()];
  kept.insert(kept.end(), effects.begin(), effects.end());
  if (auto conflict = find_conflict(ppa, effects, literals_)) {
    report.conflict = *conflict;
    ++stats_.conflicts;
    report.conflict_resolved = increase_priority(
        tree_, ppa, effects, literals_, safety_count_, limits_.max_priority_moves, report.moves,
        [this](const Literal& served) -> bt::ControlNode& { return make_guard(served); });
    stats_.priority_moves += report.moves.size();
  }
  report.path = path_to(ppa);
  report.tree_size = tree_nodes_;
  report.cpu_seconds = sw.cpu_seconds();
}

std::optional<RefineResult> PabtPlanner::refresh_stale_subtree(
    const std::vector<Candidate>& candidates, const Stopwatch& sw) {
  for (auto c = candidates.rbegin(); c != candidates.rend(); ++c) {  // deepest first
    if (!is_expanded_node(*c->node)) continue;
    if (stats_.expansions >= limits_.max_expansions || tree_nodes_ >= limits_.max_tree_nodes)
      return std::nullopt;
    const Literal& lit = c->node->literal();
    int& refreshes = refreshes_[lit];
    if (refreshes >= limits_.max_retries_per_action) continue;
    ++refreshes;
    auto& ppa = *static_cast<bt::PpaFallback*>(c->node->parent());
    std::set<std::string> present;
    for (const bt::Node* alternative : ppa.children())
      present.insert(std::string(alternative->name()));
    std::vector<ActionInstance> fresh = domain_.achievers(lit).found;
    std::erase_if(fresh, [&](const ActionInstance& i) { return present.count(i.name) != 0; });
    if (fresh.empty()) continue;
    RefineResult r;
    r.kind = RefineResult::Kind::Expanded;
    ExpansionReport report;
    report.condition = lit;
    report.condition_node = c->node->id();
    report.depth = c->depth;
    report.refreshed = true;
    add_alternatives(ppa, std::move(fresh), report, sw);
    r.expansion = std::move(report);
    ++stats_.expansions;
    return r;
  }
  return std::nullopt;
}

RefineResult PabtPlanner::unachievable(const Literal& condition, std::string reason,
                                       const Stopwatch& sw) {
  RefineResult r;
  r.kind = RefineResult::Kind::Unachievable;
  r.condition = condition;
  r.reason = std::move(reason);
  r.cpu_seconds = sw.cpu_seconds();
  return r;
}

std::optional<RefineResult> PabtPlanner::expand_candidate(const Candidate& c, bool duplicate,
                                                          const Stopwatch& sw) {
  const Literal& lit = c.node->literal();
  if (stats_.expansions >= limits_.max_expansions) {
    return unachievable(
        lit, "expansion limit reached (" + std::to_string(limits_.max_expansions) + " expansions)",
        sw);
  }
  if (tree_nodes_ >= limits_.max_tree_nodes) {
    return unachievable(
        lit, "tree size limit reached (" + std::to_string(limits_.max_tree_nodes) + " nodes)", sw);
  }
  if (c.depth >= limits_.max_depth) {
    dead_literals_.emplace(
        lit, "expansion depth limit (" + std::to_string(limits_.max_depth) + ") reached");
    return std::nullopt;
  }
  Instances achievers = domain_.achievers(lit);
  if (achievers.empty()) {
    dead_literals_.emplace(lit, std::move(achievers.why_not));
    return std::nullopt;
  }
  std::vector<ActionInstance> instances = std::move(achievers.found);
  RefineResult r;
  r.kind = RefineResult::Kind::Expanded;
  r.expansion = expand(*c.node, c.depth, std::move(instances), duplicate, sw);
  ++stats_.expansions;
  if (duplicate) {
    ++stats_.duplicate_expansions;
    duplicated_nodes_.insert(c.node->id());
  } else {
    expanded_literals_.insert(lit);
    expanded_order_.push_back(lit);
  }
  return r;
}

RefineResult PabtPlanner::refine() {
  Stopwatch sw;
  const std::vector<Candidate> candidates = failed_candidates();
  auto finish = [&](RefineResult r) {
    r.cpu_seconds = sw.cpu_seconds();
    stats_.cpu_seconds += r.cpu_seconds;
    recorder_->clear();  // the tree changed: what failed is known again after the next tick
    return r;
  };
  // Retries, not attempts: "retry 3 of 3" is the action's last start (its fourth attempt).
  const auto retry_of = [this](int tries) {
    return "retry " + std::to_string(tries) + " of " +
           std::to_string(limits_.max_retries_per_action);
  };
  // 1. The first failing condition, breadth-first, whose literal was not expanded before.
  for (const Candidate& c : candidates) {
    const Literal& lit = c.node->literal();
    if (expanded_literals_.count(lit) != 0 || dead_literals_.count(lit) != 0) continue;
    if (auto r = expand_candidate(c, false, sw)) return finish(std::move(*r));
  }

  // 2. Nothing new failed: a stale refinement made an action fail. Re-sample it.
  for (bt::NodeId id : recorder_->actions) {
    bt::Node* node = tree_.find(id);
    if (node == nullptr || !tree_.is_attached(*node)) continue;
    int& tries = retries_[id];
    auto* planned = dynamic_cast<PlannedAction*>(node);
    if (tries >= limits_.max_retries_per_action || (planned != nullptr && planned->gave_up())) {
      // It failed on its last attempt, or on a bound of its own that a retry cannot change:
      // never start it again (its subtree moves on).
      if (auto* action = dynamic_cast<bt::Action*>(node)) action->retire();
      continue;
    }
    ++tries;
    RefineResult r;
    r.action = std::string(node->name());
    if (planned != nullptr && planned->resample()) {
      r.kind = RefineResult::Kind::Resampled;
      ++stats_.resamples;
    } else {
      r.kind = RefineResult::Kind::Retried;
      ++stats_.retries;
    }
    r.reason = retry_of(tries);
    return finish(std::move(r));
  }

  // 3. A failing condition whose literal was expanded elsewhere, where this occurrence
  //    cannot reach it: expand it here too (once per node).
  for (const Candidate& c : candidates) {
    const Literal& lit = c.node->literal();
    if (is_expanded_node(*c.node) || duplicated_nodes_.count(c.node->id()) != 0) continue;
    if (dead_literals_.count(lit) != 0) continue;
    if (auto r = expand_candidate(c, true, sw)) return finish(std::move(*r));
  }

  // 4. A precondition nothing can achieve under the continuous parameters its action drew
  //    (no base pose reaches the placement it sampled): the action draws new ones (HBF's
  //    resampling), within its retry bound, and the precondition may be expanded again.
  for (const Candidate& c : candidates) {
    if (dead_literals_.count(c.node->literal()) == 0) continue;
    auto* planned = action_of_precondition(*c.node);
    if (planned == nullptr || !planned->samples_decide(c.node->literal())) continue;
    int& tries = retries_[planned->id()];
    if (tries >= limits_.max_retries_per_action || !planned->resample()) continue;
    ++tries;
    ++stats_.resamples;
    dead_literals_.erase(c.node->literal());
    RefineResult r;
    r.kind = RefineResult::Kind::Resampled;
    r.action = std::string(planned->name());
    r.reason =
        "no way to " + c.node->literal().to_string() + " with its samples; " + retry_of(tries);
    return finish(std::move(r));
  }

  // 5. A failing PPA subtree whose alternatives all fail: the achievers that are new in the
  //    world now become further alternatives.
  if (auto r = refresh_stale_subtree(candidates, sw)) return finish(std::move(*r));

  // 6. Unachievable: name the deepest subtree whose ways were all tried to their last attempt
  //    (what blocks, not the goal above it), else the first condition that cannot be
  //    expanded, or else the shallowest failing condition.
  if (auto exhausted = exhausted_subtree(candidates)) {
    return finish(unachievable(exhausted->first, exhausted->second, sw));
  }
  for (const Candidate& c : candidates) {
    const auto it = dead_literals_.find(c.node->literal());
    if (it != dead_literals_.end()) return finish(unachievable(it->first, it->second, sw));
  }
  if (!candidates.empty()) {
    return finish(unachievable(candidates.front().node->literal(),
                               "every alternative failed and no action can be retried", sw));
  }
  return finish(unachievable({"goal", {}}, "the tree failed without a failing condition", sw));
}

namespace {

// "Place(arm, cube, goal_zone#3)" → "Place(arm, cube, goal_zone)": the same action with
// another sample.
std::string without_samples(std::string_view name) {
  std::string out;
  for (std::size_t i = 0; i < name.size(); ++i) {
    if (name[i] == '#' && i + 1 < name.size() && name[i + 1] >= '0' && name[i + 1] <= '9') {
      while (i + 1 < name.size() && name[i + 1] >= '0' && name[i + 1] <= '9')
        ++i;
      continue;
    }
    out += name[i];
  }
  return out;
}

}  // namespace

std::optional<std::pair<Literal, std::string>> PabtPlanner::exhausted_subtree(
    const std::vector<Candidate>& candidates) const {
  for (auto c = candidates.rbegin(); c != candidates.rend(); ++c) {  // deepest first
    if (!is_expanded_node(*c->node)) continue;
    const auto& ppa = *static_cast<const bt::PpaFallback*>(c->node->parent());
    std::string why;
    bool all_retired = ppa.child_count() > 1;
    for (std::size_t i = 1; all_retired && i < ppa.child_count(); ++i) {
      const bt::Node& alternative = ppa.child(i);
      const auto kids = alternative.children();
      const bt::Node* leaf = kids.empty() ? &alternative : kids.back();
      const auto* action = dynamic_cast<const bt::Action*>(leaf);
      all_retired = action != nullptr && action->retired();
      if (!all_retired) break;
      std::string failed;
      const auto* planned = dynamic_cast<const PlannedAction*>(action);
      if (planned != nullptr) failed = planned->failure_reason();
      // Attempts, not retries: the first run and each retry after it.
      const auto tries = retries_.find(action->id());
      const int attempts = 1 + (tries == retries_.end() ? 0 : tries->second);
      const bool gave_up = planned != nullptr && planned->gave_up();
      why += (why.empty() ? "" : "; ") + std::string(action->name()) + " failed on attempt " +
             std::to_string(attempts) +
             (gave_up ? std::string(", and gave up")
                      : " of " + std::to_string(limits_.max_retries_per_action + 1)) +
             (failed.empty() ? std::string() : ": " + failed);
    }
    if (all_retired) return std::make_pair(c->node->literal(), "every way was tried: " + why);
  }
  return std::nullopt;
}

std::size_t PabtPlanner::expand_first_failing_after(const bt::Node& step, const Stopwatch& sw) {
  const bt::ControlNode* sequence = step.parent();
  if (sequence == nullptr || sequence->kind() != bt::NodeKind::Sequence) return 0;
  const auto siblings = sequence->children();
  for (auto it = siblings.begin() + static_cast<std::ptrdiff_t>(sequence->index_of(step)) + 1;
       it != siblings.end(); ++it) {
    if ((*it)->kind() != bt::NodeKind::Condition) continue;
    auto* condition = dynamic_cast<LiteralCondition*>(*it);
    if (condition == nullptr || !domain_.bind(condition->literal())()) {
      // The first condition of the Sequence that fails now: where its tick stops.
      if (condition == nullptr || guards_.count(condition->id()) != 0 ||
          duplicated_nodes_.count(condition->id()) != 0 ||
          dead_literals_.count(condition->literal()) != 0)
        return 0;
      const bool duplicate = expanded_literals_.count(condition->literal()) != 0;
      const auto r = expand_candidate({condition, ppa_depth(*condition), 0}, duplicate, sw);
      return r && r->expansion ? r->expansion->alternatives.size() : 0;
    }
  }
  return 0;
}

std::size_t PabtPlanner::resolve_cycle(const std::vector<std::string>& actions) {
  Stopwatch sw;
  std::set<std::string> wanted;
  for (const std::string& a : actions)
    wanted.insert(without_samples(a));
  std::vector<bt::PpaFallback*> involved;
  for (auto& [id, effects] : effects_) {
    auto* ppa = dynamic_cast<bt::PpaFallback*>(tree_.find(id));
    if (ppa == nullptr || !tree_.is_attached(*ppa)) continue;
    if (std::any_of(effects.begin(), effects.end(), [&](const ActionEffects& e) {
          return wanted.count(without_samples(e.action)) != 0;
        }))
      involved.push_back(ppa);
  }
  // First: protect what the cycle undoes, by the priority increase against what conflicts now.
  std::size_t changes = 0;
  for (bt::PpaFallback* ppa : involved) {
    const std::vector<ActionEffects> effects = effects_[ppa->id()];
    if (!find_conflict(*ppa, effects, literals_)) continue;
    ++stats_.conflicts;
    std::vector<PriorityMove> moves;
    increase_priority(
        tree_, *ppa, effects, literals_, safety_count_, limits_.max_priority_moves, moves,
        [this](const Literal& served) -> bt::ControlNode& { return make_guard(served); });
    stats_.priority_moves += moves.size();
    changes += moves.size();
  }
  // Else: the step the cycle repeats serves a Sequence that then fails on a condition never
  // expanded there. The planner never saw it fail: the PPA fallback above moved on to its next
  // alternative before the tree as a whole failed, and that alternative undid the step (two
  // alternatives of one Place, each putting down what the other picked). It is expanded where
  // it stands, so that the Sequence the step serves can go on.
  for (std::size_t i = 0; changes == 0 && i < involved.size(); ++i)
    changes += expand_first_failing_after(*involved[i], sw);
  // Else: a condition of those subtrees that fails now may need what its achievers, computed
  // from the world as it was, do not do (a second blocker on the route, seen only once the
  // first is lifted): its achievers from the world now become further alternatives.
  for (std::size_t i = 0; changes == 0 && i < involved.size(); ++i) {
    bt::PpaFallback& ppa = *involved[i];
    const auto* condition = dynamic_cast<const LiteralCondition*>(ppa.condition());
    if (condition == nullptr) continue;
    const Literal lit = condition->literal();
    if (domain_.bind(lit)()) continue;
    if (stats_.expansions >= limits_.max_expansions || tree_nodes_ >= limits_.max_tree_nodes) break;
    int& refreshes = refreshes_[lit];
    if (refreshes >= limits_.max_retries_per_action) continue;
    std::set<std::string> present;
    for (const bt::Node* alternative : ppa.children())
      present.insert(std::string(alternative->name()));
    std::vector<ActionInstance> fresh = domain_.achievers(lit).found;
    std::erase_if(fresh, [&](const ActionInstance& x) { return present.count(x.name) != 0; });
    if (fresh.empty()) continue;
    ++refreshes;
    ExpansionReport report;
    report.condition = lit;
    report.condition_node = condition->id();
    report.depth = ppa_depth(*condition);
    report.refreshed = true;
    // The alternatives whose actions the cycle repeats do not fail: they succeed without making
    // the condition true (the first blocker moved aside, the second still in the way), so the
    // fallback would never pass them to reach the new ones. They are retired.
    for (std::size_t k = 1; k < ppa.child_count(); ++k) {
      const auto kids = ppa.child(k).children();
      auto* action = kids.empty() ? nullptr : dynamic_cast<bt::Action*>(kids.back());
      if (action != nullptr && wanted.count(without_samples(action->name())) != 0) action->retire();
    }
    add_alternatives(ppa, std::move(fresh), report, sw);
    ++stats_.expansions;
    changes += report.alternatives.size();
  }
  stats_.cpu_seconds += sw.cpu_seconds();
  recorder_->clear();
  return changes;
}

}  // namespace pabt::planner
