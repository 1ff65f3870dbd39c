#include "planner/relaxed_cost.hpp"

#include <algorithm>

namespace pabt::planner {

RelaxedCost::RelaxedCost(const RelevantActions& problem, SearchHeuristic heuristic)
    : problem_(problem), heuristic_(heuristic), cost_(problem.literals.size(), kUnreachable) {}

void RelaxedCost::propagate(const LiteralSet& state, bool use_sum) {
  for (LiteralId id = 0; id < cost_.size(); ++id)
    cost_[id] = state.contains(id) ? 0.0 : kUnreachable;
  // Bellman-Ford over the actions until nothing gets cheaper: the problems are small (tens to
  // a few hundred actions) and the costs settle within a few passes (one per plan step of the
  // relaxed plan's depth).
  for (bool changed = true; changed;) {
    changed = false;
    for (const GroundAction& a : problem_.actions) {
      double c = 0.0;
      for (LiteralId p : a.pre) {
        c = use_sum ? c + cost_[p] : std::max(c, cost_[p]);
        if (c == kUnreachable) break;
      }
      if (c == kUnreachable) continue;
      c += a.instance.cost;
      for (LiteralId q : a.add) {
        if (c < cost_[q]) {
          cost_[q] = c;
          changed = true;
        }
      }
    }
  }
}

const std::vector<double>& RelaxedCost::literal_costs(const LiteralSet& state) {
  propagate(state, heuristic_ == SearchHeuristic::Add);
  return cost_;
}

double RelaxedCost::estimate(const LiteralSet& state) {
  if (heuristic_ == SearchHeuristic::Blind) {
    // Still detect dead ends, which costs one h_max pass and keeps the search optimal.
    propagate(state, false);
    for (std::size_t g = 0; g < problem_.goals.size(); ++g) {
      if (goal_cost(g) == kUnreachable) return kUnreachable;
    }
    return 0.0;
  }
  const bool use_sum = heuristic_ == SearchHeuristic::Add;
  propagate(state, use_sum);
  double h = 0.0;
  for (std::size_t g = 0; g < problem_.goals.size(); ++g) {
    const double c = goal_cost(g);
    if (c == kUnreachable) return kUnreachable;
    h = use_sum ? h + c : std::max(h, c);
  }
  return h;
}

double RelaxedCost::goal_cost(std::size_t goal) const {
  // A disjunction costs its cheapest alternative: reaching that one is enough (still
  // admissible under h_max).
  double c = kUnreachable;
  for (LiteralId id : problem_.goals[goal])
    c = std::min(c, cost_[id]);
  return c;
}

}  // namespace pabt::planner
