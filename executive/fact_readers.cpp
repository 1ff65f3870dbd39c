// `facts:` and `changes:`: the state of a domain without a world (DomainBinding::has_world
// false), as ground literals over its predicates.

#include "executive/literal_reader.hpp"
#include "executive/section_readers.hpp"
#include "executive/value_ranges.hpp"

namespace pabt::executive {

std::vector<planner::Literal> read_facts(LoadContext& ctx, const Item& item) {
  std::vector<planner::Literal> out;
  for (const Item& element : ctx.yaml.sequence(item))
    out.push_back(read_literal(ctx, element, LiteralUse::Goal));
  return out;
}

std::vector<FactChange> read_changes(LoadContext& ctx, const Item& item) {
  const YamlReader& yaml = ctx.yaml;
  std::vector<FactChange> out;
  for (const Item& element : yaml.sequence(item)) {
    const Mapping m = yaml.mapping(element, "in a change", {"name", "at", "adds", "removes"});
    FactChange change;
    change.name = ctx.define(m.require("name"), EntityKind::Event);
    change.time = yaml.number(m.require("at"), Range{0.0, kMaxSimTimeLimit, false});
    if (const auto v = m.get("adds")) change.adds = read_facts(ctx, *v);
    if (const auto v = m.get("removes")) change.removes = read_facts(ctx, *v);
    if (change.adds.empty() && change.removes.empty()) {
      yaml.fail(element, "a change adds or removes at least one fact");
    }
    change.mark = element.mark;
    out.push_back(std::move(change));
  }
  return out;
}

}  // namespace pabt::executive
