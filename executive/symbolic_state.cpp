#include "executive/symbolic_state.hpp"

#include <algorithm>
#include <cmath>

namespace pabt::executive {

namespace {

std::string describe(const FactChange& c) {
  std::string text;
  const auto list = [&text](const char* verb, const std::vector<planner::Literal>& facts) {
    if (facts.empty()) return;
    text += text.empty() ? "" : "; ";
    text += verb;
    for (std::size_t i = 0; i < facts.size(); ++i)
      text += (i == 0 ? " " : ", ") + facts[i].to_string();
  };
  list("removes", c.removes);
  list("adds", c.adds);
  return text;
}

}  // namespace

SymbolicState::SymbolicState(const Scenario& s)
    : facts_(s.facts.begin(), s.facts.end()), changes_(s.changes) {
  std::stable_sort(changes_.begin(), changes_.end(),
                   [](const FactChange& a, const FactChange& b) { return a.time < b.time; });
}

void SymbolicState::apply(const std::vector<planner::Literal>& adds,
                          const std::vector<planner::Literal>& deletes) {
  for (const planner::Literal& pattern : deletes) {
    std::erase_if(facts_, [&](const planner::Literal& f) { return f.matched_by(pattern); });
  }
  facts_.insert(adds.begin(), adds.end());
}

void SymbolicState::advance(double dt) {
  nanoseconds_ += std::llround(dt * 1e9);
  time_ = static_cast<double>(nanoseconds_) / 1e9;
  // As the world's events: one due at t fires at the first step that reaches t.
  while (next_change_ < changes_.size() && changes_[next_change_].time <= time_ + 1e-9) {
    const FactChange& c = changes_[next_change_++];
    apply(c.adds, c.removes);
    reports_.push_back({time_, world::Report::Type::Event, c.name, "FactChange", describe(c)});
  }
}

std::vector<world::Report> SymbolicState::drain_reports() {
  std::vector<world::Report> out;
  out.swap(reports_);
  return out;
}

}  // namespace pabt::executive
