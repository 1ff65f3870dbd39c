#include "executive/scenario_loader.hpp"

#include <stdexcept>
#include <system_error>

#include "executive/literal_reader.hpp"
#include "executive/load_context.hpp"
#include "executive/random_ranges.hpp"
#include "executive/section_readers.hpp"
#include "executive/yaml_document.hpp"
#include "executive/yaml_reader.hpp"

namespace pabt::executive {

namespace {

const std::vector<std::string> kTopLevelKeys = {
    "name",      "description", "seed",    "robot",  "physics", "floor",  "battery", "charger",
    "furniture", "objects",     "regions", "movers", "events",  "faults", "goals",   "safety",
    "tree",      "limits",      "expect",  "facts",  "changes", "domain"};

// The sections that describe a simulated world, and those of a domain without one.
const std::vector<std::string> kWorldKeys = {"robot",   "physics",   "floor",   "battery",
                                             "charger", "furniture", "objects", "regions",
                                             "movers",  "events",    "faults"};
const std::vector<std::string> kSymbolicKeys = {"facts", "changes"};

// A caller's mistake, not the file's: found before the file is read.
void check_options(const LoadOptions& options) {
  for (const ParameterType& t : options.types) {
    if (is_known_parameter_type(t.name)) {
      throw std::invalid_argument("parameter type '" + t.name +
                                  "' is a scene type (object, region, arm, place, mover): give "
                                  "the domain's own type another name");
    }
  }
  for (const PredicateSignature& p : options.predicates) {
    for (const std::string& type : p.param_types) {
      if (!is_known_parameter_type(type) && find_parameter_type(options, type) == nullptr) {
        throw std::invalid_argument("predicate '" + p.name + "': unknown parameter type '" + type +
                                    "' (use object, region, arm, place or mover, or declare it "
                                    "in LoadOptions::types)");
      }
    }
  }
}

// A file's sections must suit its domain: a world's, or the facts of a domain without one.
void check_sections(const YamlReader& yaml, const Mapping& top, const LoadOptions& options) {
  const std::vector<std::string>& foreign = options.has_world ? kSymbolicKeys : kWorldKeys;
  for (const std::string& key : foreign) {
    const auto v = top.get(key);
    if (!v) continue;
    yaml.fail(*v, options.has_world
                      ? "the " + options.domain_name +
                            " domain reads its state from the world (robot:, objects:, ...), "
                            "not from '" +
                            key + "'"
                      : "the " + options.domain_name + " domain has no world: '" + key +
                            "' does not apply (its state is given by facts: and changes:)");
  }
}

std::filesystem::path absolute_path(const std::filesystem::path& file) {
  std::error_code ec;
  std::filesystem::path abs = std::filesystem::absolute(file, ec);
  return (ec ? file : abs).lexically_normal();
}

// The seed comes first: every random range is drawn from it, so it cannot be one.
std::uint64_t read_seed(const YamlDocument& doc, const LoadOptions& options) {
  const RandomRanges no_ranges(doc);
  const YamlReader yaml(doc, no_ranges);
  const Mapping top = yaml.mapping(yaml.root(""), "at the top level", kTopLevelKeys);
  std::uint64_t seed = 1;
  if (const auto v = top.get("seed")) {
    if (v->node.IsMap()) {
      yaml.fail(*v, "cannot be random: random ranges are drawn from the seed");
    }
    seed = yaml.unsigned_integer(*v);
  }
  return options.seed.value_or(seed);
}

Scenario load(const std::filesystem::path& file, const LoadOptions& options) {
  const YamlDocument doc = YamlDocument::load(file);
  if (!doc.root().IsMap()) {
    fail(doc.mark(doc.root()), "a scenario is a mapping of keys (robot, objects, goals, ...)");
  }
  Scenario s;
  s.file = absolute_path(file);
  s.world.base_dir = s.file.parent_path();
  s.seed = read_seed(doc, options);
  s.world.seed = s.seed;

  const RandomRanges ranges(doc, s.seed);
  const YamlReader yaml(doc, ranges);
  LoadContext ctx(yaml, options);
  const Mapping top = yaml.mapping(yaml.root(""), "at the top level", kTopLevelKeys);

  s.name = s.file.stem().string();
  if (const auto v = top.get("name")) s.name = yaml.text(*v);
  if (const auto v = top.get("description")) s.description = yaml.text(*v);

  if (const auto v = top.get("domain")) {
    s.domain = read_domain_choice(yaml, *v);
    if (s.domain->name != options.domain_name) {
      fail(s.domain->name_mark, "the file is for the " + s.domain->name +
                                    " domain; it is loaded here with the " + options.domain_name +
                                    " domain");
    }
  }
  check_sections(yaml, top, options);
  if (options.has_world) {
    s.world.robot =
        read_robot(ctx, top.require("robot"), s.world.base_dir, s.robot_mark, s.robot_marks);
  }
  if (const auto v = top.get("facts")) s.facts = read_facts(ctx, *v);
  if (const auto v = top.get("changes")) s.changes = read_changes(ctx, *v);
  s.world.physics = read_physics(ctx, top.get("physics"), top.get("floor"));
  if (const auto v = top.get("battery")) {
    s.world.battery = read_battery(ctx, *v, s.limits.battery_low);
  }
  if (const auto v = top.get("charger")) s.world.charger = read_charger(ctx, *v);
  if (const auto v = top.get("furniture")) s.world.furniture = read_furniture(ctx, *v);
  if (const auto v = top.get("objects")) s.world.objects = read_objects(ctx, *v, s.object_tags);
  if (const auto v = top.get("regions")) s.world.regions = read_regions(ctx, *v);
  if (const auto v = top.get("movers")) s.world.movers = read_movers(ctx, *v);
  if (const auto v = top.get("events")) {
    s.world.events = read_events(ctx, *v, s.world.battery.capacity, s.object_tags);
  }
  if (const auto v = top.get("faults")) s.world.faults = read_faults(ctx, *v);
  s.goals = read_goals(ctx, top.require("goals"));
  if (const auto v = top.get("safety")) s.safety = read_safety(ctx, *v);
  if (const auto v = top.get("tree")) s.tree = read_tree_file(ctx, *v, s.world.base_dir);
  if (const auto v = top.get("limits")) read_limits(ctx, *v, s.limits);
  check_steps_per_tick(ctx, s, top.get("physics"), top.get("limits"));
  if (const auto v = top.get("expect")) s.expect = read_expect(ctx, *v, s.expect_by_executive);

  // Names may be used before (or without) the section that defines them: check them last.
  ctx.run_deferred_checks();
  s.marks = ctx.names.marks();
  return s;
}

// The readers check every node's type before using it, so yaml-cpp should never throw; if it
// does, the promise stands: a ScenarioError that names the place.
ScenarioError yaml_error(const std::filesystem::path& file, const YAML::Exception& e) {
  const int line = e.mark.line < 0 ? 0 : e.mark.line + 1;
  return ScenarioError({file, line, e.mark.column < 0 ? 0 : e.mark.column + 1},
                       "YAML error: " + e.msg);
}

}  // namespace

std::optional<DomainChoice> read_domain_choice(const std::filesystem::path& file) {
  try {
    const YamlDocument doc = YamlDocument::load(file);
    if (!doc.root().IsMap()) {
      fail(doc.mark(doc.root()), "a scenario is a mapping of keys (robot, objects, goals, ...)");
    }
    const RandomRanges no_ranges(doc);
    const YamlReader yaml(doc, no_ranges);
    const Mapping top = yaml.mapping(yaml.root(""), "at the top level", kTopLevelKeys);
    const auto v = top.get("domain");
    if (!v) return std::nullopt;
    return read_domain_choice(yaml, *v);
  } catch (const YAML::Exception& e) {
    throw yaml_error(file, e);
  }
}

Scenario load_scenario(const std::filesystem::path& file, const LoadOptions& options) {
  check_options(options);
  try {
    return load(file, options);
  } catch (const YAML::Exception& e) {
    throw yaml_error(file, e);
  }
}

}  // namespace pabt::executive
