#include "planner/relevant_actions.hpp"

#include <algorithm>
#include <deque>

#include "planner/effects.hpp"

namespace pabt::planner {

std::optional<LiteralId> RelevantActions::find(const Literal& literal) const {
  const auto it = std::find(literals.begin(), literals.end(), literal);
  if (it == literals.end()) return std::nullopt;
  return static_cast<LiteralId>(it - literals.begin());
}

bool RelevantActions::goals_hold(const LiteralSet& state) const {
  return std::all_of(goals.begin(), goals.end(), [&](const std::vector<LiteralId>& alternatives) {
    return std::any_of(alternatives.begin(), alternatives.end(),
                       [&](LiteralId id) { return state.contains(id); });
  });
}

std::string RelevantActions::goal_text(std::size_t goal) const {
  Condition c;
  for (LiteralId id : goals[goal])
    c.any_of.push_back(literals[id]);
  return c.to_string();
}

namespace {

using Context = std::vector<LiteralId>;  // sorted

bool adds_literal(const ActionInstance& inst, const Literal& literal) {
  return makes_true(inst.adds, inst.deletes, literal);
}

bool deletes_literal(const ActionInstance& inst, const Literal& literal) {
  return makes_false(inst.adds, inst.deletes, literal);
}

// Adds `c` to a set of contexts kept minimal: none includes another.
void add_minimal(std::vector<Context>& contexts, const Context& c) {
  for (const Context& k : contexts) {
    if (std::includes(c.begin(), c.end(), k.begin(), k.end())) return;  // k is weaker
  }
  std::erase_if(contexts, [&](const Context& k) {
    return std::includes(k.begin(), k.end(), c.begin(), c.end());
  });
  contexts.push_back(c);
}

// An instance as collected, before contexts are attached.
struct Collected {
  ActionInstance instance;
  LiteralId purpose = 0;
  std::vector<LiteralId> pre, add;
  std::vector<std::vector<LiteralId>> any_pre;  // the alternatives of each disjunctive one
  std::vector<LiteralId> offered_for;           // literals whose achievers returned it
};

// Every choice of one alternative from each disjunction (their cartesian product, in order:
// the first alternatives first); one empty choice when there is no disjunction.
std::vector<std::vector<LiteralId>> choices(const std::vector<std::vector<LiteralId>>& any_pre) {
  std::vector<std::vector<LiteralId>> out{{}};
  for (const std::vector<LiteralId>& alternatives : any_pre) {
    std::vector<std::vector<LiteralId>> next;
    for (const std::vector<LiteralId>& prefix : out) {
      for (LiteralId a : alternatives) {
        next.push_back(prefix);
        next.back().push_back(a);
      }
    }
    out = std::move(next);
  }
  return out;
}

// Builds the table of literals and the queue of literals whose achievers are due.
class Collector {
 public:
  explicit Collector(const std::function<bool(const Literal&)>& holds) : holds_(holds) {}

  LiteralId need(const Literal& literal, Context context) {
    const LiteralId id = intern(literal);
    std::sort(context.begin(), context.end());
    add_minimal(contexts_[id], context);
    if (!needed_[id]) {
      needed_[id] = true;
      schedule_if_due(id);
    }
    return id;
  }

  void add(ActionInstance inst, LiteralId purpose) {
    for (Collected& c : collected_) {
      if (c.instance.name == inst.name) {  // offered for another literal already
        c.offered_for.push_back(purpose);
        return;
      }
    }
    Collected c;
    Context before;
    for (const Literal& p : inst.preconditions) {
      c.pre.push_back(need(p, before));
      before.push_back(c.pre.back());
    }
    for (const Condition& disjunction : inst.any_of_preconditions) {
      std::vector<LiteralId>& alternatives = c.any_pre.emplace_back();
      for (const Literal& l : disjunction.any_of)
        alternatives.push_back(need(l, before));
    }
    for (const Literal& l : inst.adds)
      c.add.push_back(intern(l));
    c.purpose = purpose;
    c.offered_for.push_back(purpose);
    c.instance = std::move(inst);
    // A literal that holds now but that this instance deletes may have to be achieved again.
    for (LiteralId id = 0; id < out_.literals.size(); ++id) {
      if (needed_[id] && !scheduled_[id] && deletes_literal(c.instance, out_.literals[id])) {
        schedule(id);
      }
    }
    collected_.push_back(std::move(c));
  }

  /// Whether `literal` holds in the world now (evaluated once per literal).
  bool holds(const Literal& literal) { return holds_now_[intern(literal)]; }

  bool has_due() const { return !due_.empty(); }
  LiteralId next_due() {
    const LiteralId id = due_.front();
    due_.pop_front();
    return id;
  }

  RelevantActions finish() {
    out_.now = LiteralSet(out_.literals.size());
    for (LiteralId id = 0; id < out_.literals.size(); ++id) {
      if (holds_now_[id]) out_.now.insert(id);
    }
    for (Collected& c : collected_) {
      std::vector<LiteralId> del;
      for (LiteralId id = 0; id < out_.literals.size(); ++id) {
        if (deletes_literal(c.instance, out_.literals[id])) del.push_back(id);
        // A negated literal is added by a delete, which `add` (from the adds) lacks.
        const Literal& l = out_.literals[id];
        if (l.negated && adds_literal(c.instance, l) &&
            std::find(c.add.begin(), c.add.end(), id) == c.add.end()) {
          c.add.push_back(id);
        }
      }
      std::vector<Context> contexts;
      for (LiteralId l : c.offered_for) {
        for (const Context& k : contexts_[l])
          add_minimal(contexts, k);
      }
      const std::vector<std::vector<LiteralId>> chosen = choices(c.any_pre);
      for (const Context& k : contexts) {
        for (const std::vector<LiteralId>& choice : chosen) {
          GroundAction a{c.instance, out_.literals[c.purpose], c.pre, c.add, del};
          for (const std::vector<LiteralId>* extra : {&choice, &k}) {
            for (LiteralId id : *extra) {
              if (std::find(a.pre.begin(), a.pre.end(), id) == a.pre.end()) a.pre.push_back(id);
            }
          }
          out_.actions.push_back(std::move(a));
        }
      }
    }
    return std::move(out_);
  }

  RelevantActions& out() { return out_; }

 private:
  LiteralId intern(const Literal& literal) {
    if (const auto it = ids_.find(literal); it != ids_.end()) return it->second;
    const auto id = static_cast<LiteralId>(out_.literals.size());
    out_.literals.push_back(literal);
    ids_.emplace(literal, id);
    holds_now_.push_back(holds_(literal));
    needed_.push_back(false);
    scheduled_.push_back(false);
    contexts_.emplace_back();
    return id;
  }

  void schedule_if_due(LiteralId id) {
    if (scheduled_[id]) return;
    bool due = !holds_now_[id];
    for (std::size_t i = 0; !due && i < collected_.size(); ++i)
      due = deletes_literal(collected_[i].instance, out_.literals[id]);
    if (due) schedule(id);
  }

  void schedule(LiteralId id) {
    scheduled_[id] = true;
    due_.push_back(id);
  }

  const std::function<bool(const Literal&)>& holds_;
  RelevantActions out_;
  std::map<Literal, LiteralId> ids_;
  std::vector<bool> holds_now_, needed_, scheduled_;
  std::vector<std::vector<Context>> contexts_;  // by literal: where it is needed
  std::vector<Collected> collected_;
  std::deque<LiteralId> due_;  // FIFO: breadth-first from the goals, like PA-BT's expansion
};

}  // namespace

RelevantActions collect_relevant_actions(const Domain& domain, const std::vector<Condition>& goals,
                                         const std::function<bool(const Literal&)>& holds,
                                         const RelevanceBounds& bounds) {
  Collector c(holds);
  for (const Condition& g : goals) {
    // A disjunctive goal that holds now is kept through the alternatives that hold: the others
    // are not needed, and their achievers not computed (PA-BT's Fallback, which succeeds
    // through them, does not expand the others either).
    std::vector<Literal> needed;
    for (const Literal& l : g.any_of) {
      if (c.holds(l)) needed.push_back(l);
    }
    if (needed.empty()) needed = g.any_of;
    std::vector<LiteralId> alternatives;
    for (const Literal& l : needed)
      alternatives.push_back(c.need(l, {}));
    c.out().goals.push_back(std::move(alternatives));
  }
  while (c.has_due()) {
    if (c.out().instantiations >= bounds.max_instantiations) {
      c.out().stopped = "expansion limit reached (" + std::to_string(bounds.max_instantiations) +
                        " literals expanded)";
      break;
    }
    if (bounds.should_stop) {
      if (auto why = bounds.should_stop()) {
        c.out().stopped = *why;
        break;
      }
    }
    const LiteralId id = c.next_due();
    const Literal literal = c.out().literals[id];
    ++c.out().instantiations;
    Instances found = domain.achievers(literal);
    if (found.empty()) c.out().why_not.emplace(id, std::move(found.why_not));
    for (ActionInstance& inst : found.found)
      c.add(std::move(inst), id);
  }
  return c.finish();
}

}  // namespace pabt::planner
