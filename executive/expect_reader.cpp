#include <map>

#include "executive/literal_reader.hpp"
#include "executive/message_text.hpp"
#include "executive/section_readers.hpp"
#include "executive/yaml_scalars.hpp"

namespace pabt::executive {

namespace {

using FactKind = ExpectedFact::Kind;

struct FactKey {
  const char* key;
  FactKind kind;
};

const std::vector<FactKey>& fact_keys() {
  static const std::vector<FactKey> keys = {
      {"halted", FactKind::Halted},
      {"started", FactKind::Started},
      {"never_started", FactKind::NeverStarted},
      {"completed", FactKind::Completed},
      {"event_fired", FactKind::EventFired},
      {"fault_fired", FactKind::FaultFired},
      {"no_expansion_after", FactKind::NoExpansionAfter},
      {"fallback_over", FactKind::FallbackOver},
      {"conflict_resolved", FactKind::ConflictResolved},
      {"action_order", FactKind::ActionOrder},
  };
  return keys;
}

// An action name as traces show it ("Pick", "MoveTo(arm, ball)", "Push(*)"), syntax-checked.
std::string action_name(LoadContext& ctx, const Item& item) {
  return read_action_pattern(ctx, item);
}

ExpectedFact read_fact(LoadContext& ctx, const Item& item) {
  const YamlReader& yaml = ctx.yaml;
  std::vector<std::string> allowed;
  for (const FactKey& k : fact_keys())
    allowed.push_back(k.key);
  const Mapping m = yaml.mapping(item, "in an expected fact", allowed);
  const std::vector<std::string> keys = m.keys();
  if (keys.empty()) {
    yaml.fail(item, "expected a fact: a mapping with one of the keys " + join(allowed));
  }
  if (keys.size() > 1) {
    fail(m.key_mark(keys[1]),
         "an expected fact has one key; write '" + keys[1] + "' as its own list item");
  }
  ExpectedFact fact;
  fact.mark = item.mark;
  const Item value = *m.get(keys[0]);
  for (const FactKey& k : fact_keys()) {
    if (keys[0] == k.key) fact.kind = k.kind;
  }
  switch (fact.kind) {
    case FactKind::Halted:
    case FactKind::Started:
    case FactKind::NeverStarted:
    case FactKind::Completed:
      fact.name = action_name(ctx, value);
      break;
    case FactKind::EventFired:
      fact.name = ctx.reference(value, NameType::Event);
      break;
    case FactKind::FaultFired:
      fact.name = ctx.reference(value, NameType::Fault);
      break;
    case FactKind::NoExpansionAfter:
      fact.name = ctx.reference(value, NameType::EventOrFault);
      break;
    case FactKind::FallbackOver:
    case FactKind::ActionOrder: {
      for (const Item& name : yaml.sequence(value))
        fact.names.push_back(action_name(ctx, name));
      const std::size_t needed = fact.kind == FactKind::ActionOrder ? 2 : 1;
      if (fact.names.size() < needed) {
        yaml.fail(value, "expected a list of at least " + std::to_string(needed) +
                             (needed == 1 ? " action" : " actions") + ", got " +
                             std::to_string(fact.names.size()));
      }
      break;
    }
    case FactKind::ConflictResolved:
      // There is no "no conflict" fact: `false` would read as one and check nothing.
      if (!yaml.boolean(value)) {
        yaml.fail(value, "only 'true' can be expected (leave the fact out otherwise)");
      }
      break;
  }
  return fact;
}

Outcome read_outcome(const YamlReader& yaml, const Item& item) {
  const std::string outcome =
      yaml.keyword(item, {"goal_reached", "unachievable", "time_limit", "livelock"});
  if (outcome == "goal_reached") return Outcome::GoalReached;
  if (outcome == "unachievable") return Outcome::Unachievable;
  if (outcome == "livelock") return Outcome::Livelock;
  return Outcome::TimeLimit;
}

// `min_<what>` and `max_<what>`, integers ≥ 0, min not above max (counting bounds the block
// already has: an override may give one of the two). An error is put at the key given here.
void read_count_bounds(const YamlReader& yaml, const Mapping& m, const std::string& what,
                       std::optional<std::size_t>& min, std::optional<std::size_t>& max) {
  const auto lo = m.get("min_" + what);
  const auto hi = m.get("max_" + what);
  if (lo) min = static_cast<std::size_t>(yaml.integer(*lo, 0));
  if (hi) max = static_cast<std::size_t>(yaml.integer(*hi, 0));
  if (min && max && *min > *max) {
    const std::string values = " (" + std::to_string(*min) + " > " + std::to_string(*max) + ")";
    if (lo) yaml.fail(*lo, "greater than max_" + what + values + ": no run can pass");
    yaml.fail(*hi, "less than min_" + what + values + ": no run can pass");
  }
}

// The keys of `expect:` and of its per-executive overrides.
const std::vector<std::string>& expectation_keys() {
  static const std::vector<std::string> keys = {"outcome",
                                                "max_sim_time",
                                                "min_sim_time",
                                                "max_expansions",
                                                "min_expansions",
                                                "unachievable_condition",
                                                "failure_class",
                                                "min_conflicts",
                                                "max_conflicts",
                                                "min_priority_moves",
                                                "max_priority_moves",
                                                "first_action",
                                                "expansions_of",
                                                "facts"};
  return keys;
}

// The executives an `expect:` block may override keys for.
const std::vector<std::string>& executive_names() {
  static const std::vector<std::string> names = {"pabt", "replan"};
  return names;
}

// Puts the keys `m` gives into `e`, each in place of the value `e` had.
void read_expectation_keys(LoadContext& ctx, const Mapping& m, Expectations& e) {
  const YamlReader& yaml = ctx.yaml;
  if (const auto v = m.get("outcome")) {
    e.outcome = read_outcome(yaml, *v);
    // A new outcome drops what was said about the old one.
    e.unachievable_condition.reset();
    e.failure_class.reset();
  }
  const auto max_time = m.get("max_sim_time");
  const auto min_time = m.get("min_sim_time");
  if (max_time) e.max_sim_time = yaml.number(*max_time, Bound::NonNegative);
  if (min_time) e.min_sim_time = yaml.number(*min_time, Bound::NonNegative);
  if ((min_time || max_time) && e.min_sim_time && e.max_sim_time &&
      *e.min_sim_time > *e.max_sim_time) {
    const std::string values = " (" + format_number(*e.min_sim_time) + " > " +
                               format_number(*e.max_sim_time) + "): no run can pass";
    if (min_time) yaml.fail(*min_time, "greater than max_sim_time" + values);
    yaml.fail(*max_time, "less than min_sim_time" + values);
  }
  read_count_bounds(yaml, m, "expansions", e.min_expansions, e.max_expansions);
  if (const auto v = m.get("unachievable_condition")) {
    if (e.outcome != Outcome::Unachievable) {
      fail(m.key_mark("unachievable_condition"),
           "unachievable_condition needs 'outcome: unachievable'");
    }
    e.unachievable_condition = read_literal(ctx, *v, LiteralUse::Condition);
  }
  if (const auto v = m.get("failure_class")) {
    if (e.outcome == Outcome::GoalReached) {
      fail(m.key_mark("failure_class"),
           "a run that reaches its goal has no failure class: leave out 'outcome: goal_reached'");
    }
    e.failure_class = yaml.text(*v);
  }
  read_count_bounds(yaml, m, "conflicts", e.min_conflicts, e.max_conflicts);
  read_count_bounds(yaml, m, "priority_moves", e.min_priority_moves, e.max_priority_moves);
  if (const auto v = m.get("first_action")) e.first_action = action_name(ctx, *v);
  if (const auto v = m.get("expansions_of")) {
    e.expansions_of.clear();
    for (const Item& entry : yaml.sequence(*v)) {
      const Mapping x = yaml.mapping(entry, "in expansions_of", {"condition", "min", "max"});
      Expectations::ExpansionsOf bound;
      bound.mark = entry.mark;
      const auto condition = x.get("condition");
      if (!condition) yaml.fail(entry, "an expansions_of entry needs 'condition'");
      bound.condition = read_literal(ctx, *condition, LiteralUse::Condition).to_string();
      if (const auto n = x.get("min")) bound.min = static_cast<std::size_t>(yaml.integer(*n, 0));
      if (const auto n = x.get("max")) bound.max = static_cast<std::size_t>(yaml.integer(*n, 0));
      if (!bound.min && !bound.max) yaml.fail(entry, "an expansions_of entry needs 'min' or 'max'");
      if (bound.min && bound.max && *bound.min > *bound.max) {
        yaml.fail(*x.get("min"), "greater than max (" + std::to_string(*bound.min) + " > " +
                                     std::to_string(*bound.max) + "): no run can pass");
      }
      e.expansions_of.push_back(std::move(bound));
    }
  }
  if (const auto v = m.get("facts")) {
    e.facts.clear();
    for (const Item& fact : yaml.sequence(*v))
      e.facts.push_back(read_fact(ctx, fact));
  }
}

}  // namespace

Expectations read_expect(LoadContext& ctx, const Item& item,
                         std::map<std::string, Expectations, std::less<>>& by_executive) {
  const YamlReader& yaml = ctx.yaml;
  std::vector<std::string> allowed = expectation_keys();
  allowed.insert(allowed.end(), executive_names().begin(), executive_names().end());
  const Mapping m = yaml.mapping(item, "in expect", allowed);
  Expectations e;
  e.mark = item.mark;
  read_expectation_keys(ctx, m, e);
  // `pabt:` / `replan:`: the keys a run under that executive checks in place of the block's.
  for (const std::string& executive : executive_names()) {
    const auto v = m.get(executive);
    if (!v) continue;
    std::vector<std::string> keys = expectation_keys();
    keys.insert(keys.end(), executive_names().begin(), executive_names().end());
    const Mapping o = yaml.mapping(*v, "in expect's " + executive + " overrides", keys);
    for (const std::string& nested : executive_names()) {
      if (o.has(nested)) {
        fail(o.key_mark(nested),
             "'" + nested + "' inside expect's " + executive +
                 " overrides: give each executive's overrides in expect: itself");
      }
    }
    if (o.keys().empty()) yaml.fail(*v, "expect's " + executive + " overrides are empty");
    Expectations for_it = e;
    for_it.mark = v->mark;
    read_expectation_keys(ctx, o, for_it);
    by_executive.insert_or_assign(executive, std::move(for_it));
  }
  return e;
}

}  // namespace pabt::executive
