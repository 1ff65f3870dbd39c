#pragma once

// What the section readers share while one scenario file is loaded.

#include <cstddef>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "executive/name_registry.hpp"
#include "executive/scenario_loader.hpp"
#include "executive/yaml_reader.hpp"

namespace pabt::executive {

struct LoadContext {
  LoadContext(const YamlReader& reader, const LoadOptions& load_options)
      : yaml(reader), options(load_options) {}

  const YamlReader& yaml;
  const LoadOptions& options;
  NameRegistry names;
  /// Waypoint count of each mover, for `mover_at` facts.
  std::map<std::string, std::size_t> mover_waypoints;
  /// Objects some `remove_object` event removes (every option of a `{choice}`).
  std::set<std::string> removed_objects;
  /// Events whose trigger is another event's firing (`when: {event_fired: NAME}`), with the
  /// place of the name: checked for cycles once every event is read.
  std::vector<std::tuple<std::string, std::string, SourceMark>> event_waits;
  /// Checks that need every definition: a name may be used before the section that defines
  /// it (goals before objects, an event's object that a later event adds).
  std::vector<std::function<void()>> deferred_checks;

  /// Reads the name at `item` and defines it as a `kind` (`defined_by`: the event that adds an
  /// object). Throws ScenarioError for a name already taken.
  std::string define(const Item& item, EntityKind kind, std::string defined_by = {});
  /// Reads the name at `item` and checks, once everything is defined, that it names a `type`
  /// (for a `{choice}`, every option's name is checked).
  std::string reference(const Item& item, NameType type);
  /// Checks that `name` names a `type`, once everything is defined; errors point at `mark`.
  void check_later(NameType type, std::string name, SourceMark mark, std::string label = {});
  void run_deferred_checks() const;
};

}  // namespace pabt::executive
