#include "executive/expectations.hpp"

#include <algorithm>
#include <sstream>

#include "bt/ppa_fallback.hpp"
#include "bt/traversal.hpp"

namespace pabt::executive {

bool glob_match(std::string_view pattern, std::string_view text) {
  // Iterative matching with backtracking to the last '*'.
  std::size_t p = 0, t = 0, star = std::string_view::npos, mark = 0;
  while (t < text.size()) {
    if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      mark = t;
    } else if (p < pattern.size() && pattern[p] == text[t]) {
      ++p;
      ++t;
    } else if (star != std::string_view::npos) {
      p = star + 1;
      t = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*')
    ++p;
  return p == pattern.size();
}

namespace {

std::string seconds(double t) {
  std::ostringstream o;
  o.precision(1);
  o << std::fixed << t << " s";
  return o.str();
}

const ActionEvent* first_action(const RunReport& r, ActionEvent::Kind kind,
                                const std::string& pattern) {
  for (const auto& a : r.actions) {
    if (a.kind == kind && glob_match(pattern, a.action)) return &a;
  }
  return nullptr;
}

// An action completed when it succeeded, or when it was halted because its goal came true.
bool completed(const ActionEvent& a) {
  return a.kind == ActionEvent::Kind::Succeeded ||
         (a.kind == ActionEvent::Kind::Halted && a.goal_achieved);
}

const ActionEvent* first_completion(const RunReport& r, const std::string& pattern) {
  for (const auto& a : r.actions) {
    if (completed(a) && glob_match(pattern, a.action)) return &a;
  }
  return nullptr;
}

const world::Report* first_world(const RunReport& r, world::Report::Type type,
                                 const std::string& name) {
  for (const auto& w : r.world_events) {
    if ((type == w.type) && glob_match(name, w.name)) return &w;
  }
  return nullptr;
}

// The action type ids of each PPA subtree's alternatives, in tick order.
std::vector<std::vector<std::string>> ppa_alternatives(const bt::Tree& tree) {
  std::vector<std::vector<std::string>> out;
  if (tree.root() == nullptr) return out;
  bt::for_each_preorder(static_cast<const bt::Node&>(*tree.root()),
                        [&](const bt::Node& n, std::size_t) {
                          if (n.kind() != bt::NodeKind::PpaFallback) return;
                          std::vector<std::string> types;
                          const auto kids = n.children();
                          for (std::size_t i = 1; i < kids.size(); ++i) {
                            const auto grandkids = kids[i]->children();
                            const bt::Node* action = grandkids.empty() ? kids[i] : grandkids.back();
                            if (const auto* leaf = dynamic_cast<const bt::Leaf*>(action))
                              types.emplace_back(leaf->type_id());
                          }
                          out.push_back(std::move(types));
                        });
  return out;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v)
    s += (s.empty() ? "" : ", ") + x;
  return s;
}

std::optional<std::string> check(const ExpectedFact& f, const RunReport& r, const bt::Tree& tree) {
  using K = ExpectedFact::Kind;
  switch (f.kind) {
    case K::Halted:
      if (first_action(r, ActionEvent::Kind::Halted, f.name)) return std::nullopt;
      return "expected action '" + f.name + "' to be halted, but it never was";
    case K::Started:
      if (first_action(r, ActionEvent::Kind::Started, f.name)) return std::nullopt;
      return "expected action '" + f.name + "' to start, but it never did";
    case K::NeverStarted:
      if (const auto* a = first_action(r, ActionEvent::Kind::Started, f.name)) {
        return "expected action '" + f.name + "' never to start, but '" + a->action +
               "' started at " + seconds(a->time);
      }
      return std::nullopt;
    case K::Completed:
      if (first_completion(r, f.name)) return std::nullopt;
      return "expected action '" + f.name + "' to complete, but it never did";
    case K::EventFired:
      if (first_world(r, world::Report::Type::Event, f.name)) return std::nullopt;
      return "expected event '" + f.name + "' to fire, but it did not";
    case K::FaultFired:
      if (first_world(r, world::Report::Type::Fault, f.name)) return std::nullopt;
      return "expected fault '" + f.name + "' to fire, but it did not";
    case K::NoExpansionAfter: {
      const world::Report* w = first_world(r, world::Report::Type::Event, f.name);
      if (w == nullptr) w = first_world(r, world::Report::Type::Fault, f.name);
      if (w == nullptr) return "expected no expansion after '" + f.name + "', which never fired";
      for (const auto& rec : r.refinements) {
        if (rec.time >= w->time && rec.result.kind == planner::RefineResult::Kind::Expanded) {
          return "expected no expansion after '" + f.name + "' (" + seconds(w->time) + "), but '" +
                 rec.result.expansion->condition.to_string() + "' was expanded at " +
                 seconds(rec.time);
        }
      }
      return std::nullopt;
    }
    case K::FallbackOver: {
      const auto all = ppa_alternatives(tree);
      if (std::find(all.begin(), all.end(), f.names) != all.end()) return std::nullopt;
      return "expected the final tree to hold a fallback over [" + join(f.names) +
             "], but no PPA subtree has exactly those alternatives";
    }
    case K::ConflictResolved:
      for (const auto& rec : r.refinements) {
        const auto& x = rec.result.expansion;
        if (x && x->conflict && x->conflict_resolved) return std::nullopt;
      }
      return "expected a conflict to be found and resolved, but none was";
    case K::ActionOrder: {
      std::size_t next = 0;
      for (const auto& a : r.actions) {
        if (next < f.names.size() && completed(a) && glob_match(f.names[next], a.action)) {
          ++next;
        }
      }
      if (next == f.names.size()) return std::nullopt;
      return "expected actions to complete in the order [" + join(f.names) + "], but '" +
             f.names[next] + "' did not complete after the ones before it";
    }
  }
  return std::nullopt;
}

}  // namespace

std::vector<std::string> unmet_expectations(const Expectations& e, const RunReport& r,
                                            const bt::Tree& tree) {
  std::vector<std::string> unmet;
  const std::string at = e.mark.to_string() + ": ";
  if (e.outcome && *e.outcome != r.outcome) {
    std::string msg = at + "expected outcome " + std::string(to_string(*e.outcome)) + ", got " +
                      std::string(to_string(r.outcome));
    if (r.unachievable_condition) {
      msg += " (" + r.unachievable_condition->to_string() + ": " + r.unachievable_reason + ")";
    }
    unmet.push_back(msg);
  }
  if (e.max_sim_time && r.sim_time > *e.max_sim_time) {
    unmet.push_back(at + "expected at most " + seconds(*e.max_sim_time) +
                    " of simulated time, took " + seconds(r.sim_time));
  }
  if (e.min_sim_time && r.sim_time < *e.min_sim_time) {
    unmet.push_back(at + "expected at least " + seconds(*e.min_sim_time) +
                    " of simulated time, took " + seconds(r.sim_time));
  }
  if (e.max_expansions && r.expansions() > *e.max_expansions) {
    unmet.push_back(at + "expected at most " + std::to_string(*e.max_expansions) +
                    " expansions, made " + std::to_string(r.expansions()));
  }
  if (e.min_expansions && r.expansions() < *e.min_expansions) {
    unmet.push_back(at + "expected at least " + std::to_string(*e.min_expansions) +
                    " expansions, made " + std::to_string(r.expansions()));
  }
  // The expected condition may use `*` ("arm_ok(*)"): matched as a pattern over the names.
  if (e.unachievable_condition &&
      (!r.unachievable_condition ||
       !glob_match(e.unachievable_condition->to_string(), r.unachievable_condition->to_string()))) {
    unmet.push_back(at + "expected the run to name '" + e.unachievable_condition->to_string() +
                    "' unachievable, but it named " +
                    (r.unachievable_condition ? "'" + r.unachievable_condition->to_string() + "'"
                                              : std::string("nothing")));
  }
  if (e.failure_class && !glob_match(*e.failure_class, r.failure_class)) {
    unmet.push_back(at + "expected failure class '" + *e.failure_class + "', got " +
                    (r.failure_class.empty() ? std::string("none (the goal was reached)")
                                             : "'" + r.failure_class + "'"));
  }
  const auto bound = [&](const std::optional<std::size_t>& min,
                         const std::optional<std::size_t>& max, std::size_t value,
                         const std::string& what) {
    if (min && value < *min) {
      unmet.push_back(at + "expected at least " + std::to_string(*min) + " " + what + ", got " +
                      std::to_string(value));
    }
    if (max && value > *max) {
      unmet.push_back(at + "expected at most " + std::to_string(*max) + " " + what + ", got " +
                      std::to_string(value));
    }
  };
  bound(e.min_conflicts, e.max_conflicts, r.planner.conflicts, "conflicts");
  bound(e.min_priority_moves, e.max_priority_moves, r.planner.priority_moves, "priority moves");
  for (const Expectations::ExpansionsOf& x : e.expansions_of) {
    std::size_t n = 0;
    for (const auto& rec : r.refinements) {
      if (rec.result.kind == planner::RefineResult::Kind::Expanded &&
          glob_match(x.condition, rec.result.expansion->condition.to_string()))
        ++n;
    }
    const std::size_t before = unmet.size();
    bound(x.min, x.max, n, "expansions of '" + x.condition + "'");
    for (std::size_t i = before; i < unmet.size(); ++i)
      unmet[i] = x.mark.to_string() + unmet[i].substr(e.mark.to_string().size());
  }
  if (e.first_action) {
    const ActionEvent* first = nullptr;
    for (const auto& a : r.actions) {
      if (a.kind == ActionEvent::Kind::Started) {
        first = &a;
        break;
      }
    }
    if (first == nullptr || !glob_match(*e.first_action, first->action)) {
      unmet.push_back(at + "expected the first action to be '" + *e.first_action + "', but " +
                      (first ? "it was '" + first->action + "'" : std::string("none started")));
    }
  }
  for (const ExpectedFact& f : e.facts) {
    if (auto problem = check(f, r, tree)) unmet.push_back(f.mark.to_string() + ": " + *problem);
  }
  return unmet;
}

}  // namespace pabt::executive
