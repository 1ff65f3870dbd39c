#pragma once

// The names a scenario defines (furniture, objects, regions, movers, the charger, events,
// faults), the tags of its objects and the robot's arms; and the checks of the names it uses.
// All definitions share one namespace: a literal's arguments name them without saying what
// they are, and traces and expectations name events and faults the same way.

#include <optional>
#include <string>
#include <vector>

#include "executive/scenario.hpp"

namespace pabt::executive {

enum class EntityKind { Furniture, Object, AddedObject, Region, Mover, Charger, Event, Fault };

/// What a use of a name may refer to.
enum class NameType {
  Object,         ///< an object, present at the start or added by an event
  InitialObject,  ///< an object present at the start
  Region,
  Mover,
  Place,  ///< an object, a region or the charger
  Event,
  Fault,
  EventOrFault,
  Arm,  ///< checked only when the robot's arms are known
  Tag,  ///< a tag some object carries
};

class NameRegistry {
 public:
  struct Definition {
    std::string name;
    EntityKind kind;
    SourceMark mark;
    std::string defined_by;  ///< for an added object: the event that adds it
  };

  /// Records a definition. Throws ScenarioError at `mark` when the name is taken, except by
  /// an object when an event adds an object of that name (it puts an object back after an
  /// event removed it; the loader checks that some event removes it).
  void define(const std::string& name, EntityKind kind, const SourceMark& mark,
              std::string defined_by = {});
  void add_tags(const std::vector<std::string>& tags);
  /// The robot's arms, once the URDF has named them.
  void set_arms(std::vector<std::string> arms) { arms_ = std::move(arms); }
  const std::optional<std::vector<std::string>>& arms() const { return arms_; }

  const Definition* find(const std::string& name) const;
  /// Throws ScenarioError at `mark` unless `name` is something of `type`; suggests the
  /// closest name of that type. `label` (the key that holds the name) prefixes the message.
  void check(NameType type, const std::string& name, const SourceMark& mark,
             const std::string& label = {}) const;
  /// Every definition's place, in definition order (Scenario::marks).
  std::vector<std::pair<std::string, SourceMark>> marks() const;

 private:
  std::vector<Definition> definitions_;
  std::vector<std::string> tags_;
  std::optional<std::vector<std::string>> arms_;
};

}  // namespace pabt::executive
