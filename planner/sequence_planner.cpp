#include "planner/sequence_planner.hpp"

#include <algorithm>
#include <cstdint>
#include <map>
#include <optional>
#include <queue>
#include <set>
#include <unordered_map>

#include "planner/relevant_actions.hpp"
#include "planner/stopwatch.hpp"

namespace pabt::planner {

namespace {

std::string seconds_text(double s) {
  std::string t = std::to_string(s);
  t.erase(t.find_last_not_of('0') + 1);
  if (!t.empty() && t.back() == '.') t.pop_back();
  return t + " s";
}

// Why `literal` cannot be reached from the world now even with delete effects ignored: the
// first achiever's first unreachable precondition, down to a literal nothing achieves, which
// is put in `cause`.
std::string explain_unreachable(const RelevantActions& p, const std::vector<double>& cost,
                                LiteralId literal, std::set<LiteralId>& seen,
                                std::optional<LiteralId>& cause, int depth = 0) {
  const std::string name = p.literals[literal].to_string();
  if (!seen.insert(literal).second) return name + " (which needs itself)";
  if (const auto it = p.why_not.find(literal); it != p.why_not.end()) {
    cause = literal;
    return depth == 0 ? it->second : name + ": " + it->second;
  }
  for (const GroundAction& a : p.actions) {
    if (std::find(a.add.begin(), a.add.end(), literal) == a.add.end()) continue;
    for (LiteralId pre : a.pre) {
      if (cost[pre] != kUnreachable) continue;
      const std::string head = a.instance.name + " needs " + p.literals[pre].to_string();
      if (depth >= 6) return head;
      return head + ", and " + explain_unreachable(p, cost, pre, seen, cause, depth + 1);
    }
  }
  return name + " cannot be reached";
}

struct SearchNode {
  LiteralSet state;
  double g = 0.0;
  std::uint32_t parent = 0;
  std::uint32_t action = 0;  // the action that led here (unused for the root)
};

struct OpenEntry {
  double f;
  double h;
  std::uint64_t order;
  std::uint32_t node;
  // std::priority_queue pops the largest: "larger" means worse here.
  bool operator<(const OpenEntry& o) const {
    if (f != o.f) return f > o.f;
    if (h != o.h) return h > o.h;
    return order > o.order;
  }
};

// The first goal that does not hold now (the one a failed search names; a disjunction's first
// alternative), or the first goal.
Literal first_open_goal(const RelevantActions& p, const std::vector<Condition>& goals) {
  for (const std::vector<LiteralId>& alternatives : p.goals) {
    if (std::none_of(alternatives.begin(), alternatives.end(),
                     [&](LiteralId id) { return p.now.contains(id); })) {
      return p.literals[alternatives.front()];
    }
  }
  return goals.empty() ? Literal{"goal", {}} : goals.front().first();
}

}  // namespace

SequencePlanner::SequencePlanner(const Domain& domain, SearchOptions options)
    : domain_(domain), options_(std::move(options)) {}

SequencePlan SequencePlanner::plan(const std::vector<Condition>& goals_in) const {
  const Stopwatch sw;
  SequencePlan out;
  const SearchLimits& limits = options_.limits;
  auto out_of_time = [&]() -> std::optional<std::string> {
    if (sw.cpu_seconds() <= limits.max_cpu_seconds) return std::nullopt;
    return "no plan within the search's time budget (" + seconds_text(limits.max_cpu_seconds) +
           " of CPU)";
  };
  auto finish = [&](SequencePlan r) {
    r.cpu_seconds = sw.cpu_seconds();
    return r;
  };

  std::vector<Condition> goals;
  for (const Condition& g : goals_in) {
    if (std::find(goals.begin(), goals.end(), g) == goals.end()) goals.push_back(g);
  }
  const std::function<bool(const Literal&)> holds =
      options_.holds ? options_.holds
                     : std::function<bool(const Literal&)>(
                           [this](const Literal& l) { return domain_.bind(l)(); });
  RelevanceBounds bounds{limits.max_instantiations, out_of_time};
  RelevantActions p = collect_relevant_actions(domain_, goals, holds, bounds);
  if (options_.extra_cost) {
    for (GroundAction& a : p.actions)
      a.instance.cost += options_.extra_cost(a.instance);
  }
  out.instantiations = p.instantiations;
  out.literals = p.literals.size();
  out.ground_actions = p.actions.size();

  if (p.goals_hold(p.now)) {  // nothing to do (even if collection stopped early)
    out.found = true;
    return finish(std::move(out));
  }
  if (p.stopped) {
    out.failed_goal = first_open_goal(p, goals);
    out.reason = *p.stopped;
    return finish(std::move(out));
  }

  RelaxedCost heuristic(p, options_.heuristic);
  const double h0 = heuristic.estimate(p.now);
  if (h0 == kUnreachable) {
    RelaxedCost relaxed(p, SearchHeuristic::Max);
    const std::vector<double> cost = relaxed.literal_costs(p.now);
    for (std::size_t g = 0; g < p.goals.size(); ++g) {
      if (relaxed.goal_cost(g) != kUnreachable) continue;
      const std::vector<LiteralId>& alternatives = p.goals[g];
      std::optional<LiteralId> cause;
      for (LiteralId a : alternatives) {
        std::set<LiteralId> seen;
        std::optional<LiteralId> why;
        const std::string text = explain_unreachable(p, cost, a, seen, why);
        if (alternatives.size() == 1) {
          out.reason = text;
        } else {
          out.reason +=
              (out.reason.empty() ? "no alternative of " + p.goal_text(g) + " can be reached: "
                                  : std::string("; ")) +
              p.literals[a].to_string() + ": " + text;
        }
        if (!cause) cause = why;
      }
      out.failed_goal = p.literals[alternatives.front()];
      if (cause) out.blocked_at = p.literals[*cause];
      break;
    }
    return finish(std::move(out));
  }

  std::vector<SearchNode> nodes;
  nodes.push_back({p.now, 0.0, 0, 0});
  std::priority_queue<OpenEntry> open;
  std::uint64_t order = 0;
  open.push({options_.weight * h0, h0, order++, 0});
  std::unordered_map<LiteralSet, double, LiteralSetHash> best_g;
  best_g.emplace(p.now, 0.0);
  out.generated_nodes = 1;

  while (!open.empty()) {
    const OpenEntry top = open.top();
    open.pop();
    if (nodes[top.node].g > best_g[nodes[top.node].state]) continue;  // reached cheaper since
    if (p.goals_hold(nodes[top.node].state)) {
      for (std::uint32_t n = top.node; n != 0; n = nodes[n].parent) {
        const GroundAction& a = p.actions[nodes[n].action];
        out.steps.push_back({a.instance, a.purpose});
      }
      std::reverse(out.steps.begin(), out.steps.end());
      out.cost = nodes[top.node].g;
      out.found = true;
      return finish(std::move(out));
    }
    if (out.expanded_nodes >= limits.max_expanded_nodes) {
      out.failed_goal = first_open_goal(p, goals);
      out.reason = "no plan within the search's node budget (" +
                   std::to_string(limits.max_expanded_nodes) + " nodes expanded)";
      return finish(std::move(out));
    }
    if (out.expanded_nodes % 16 == 0) {
      if (auto why = out_of_time()) {
        out.failed_goal = first_open_goal(p, goals);
        out.reason = *why;
        return finish(std::move(out));
      }
    }
    ++out.expanded_nodes;
    for (std::uint32_t ai = 0; ai < p.actions.size(); ++ai) {
      const GroundAction& a = p.actions[ai];
      const SearchNode& here = nodes[top.node];
      if (!here.state.contains_all(a.pre)) continue;
      LiteralSet next = here.state;
      for (LiteralId d : a.del)
        next.erase(d);
      for (LiteralId q : a.add)
        next.insert(q);
      if (next == here.state) continue;  // changes nothing
      const double g = here.g + a.instance.cost;
      const auto known = best_g.find(next);
      if (known != best_g.end() && known->second <= g) continue;
      const double h = heuristic.estimate(next);
      if (h == kUnreachable) continue;  // a dead end: some goal is out of reach for good
      best_g.insert_or_assign(next, g);
      nodes.push_back({std::move(next), g, top.node, ai});
      ++out.generated_nodes;
      open.push(
          {g + options_.weight * h, h, order++, static_cast<std::uint32_t>(nodes.size() - 1)});
    }
  }
  out.failed_goal = first_open_goal(p, goals);
  out.reason = "no order of the relevant actions achieves the goals together (" +
               std::to_string(out.expanded_nodes) + " states explored)";
  return finish(std::move(out));
}

}  // namespace pabt::planner
