#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string_view>
#include <vector>

#include "world/scene_spec.hpp"

namespace pabt::world {

/// The kind's name as written in scenes and reports: "TakeHeldObject".
std::string_view event_kind_name(EventSpec::Kind kind);

/// When each exogenous event fires. An event with `at_time` fires at the first step that
/// starts at or after that time; an event with `when` fires at the first step that starts
/// `delay` seconds or more after the first step at which its fact held (it fires then even if
/// the fact has stopped holding: the fact started something). Each event fires once. What an
/// event does is the simulation's business; this only keeps the clock.
class EventSchedule {
 public:
  explicit EventSchedule(std::vector<EventSpec> events);

  /// Checks every event that has not fired, at the start of a step at `time`; `holds` tells
  /// whether a fact is true now. Returns the indices of the events that fire now, in scene
  /// order, and marks them fired.
  std::vector<std::size_t> due(double time, const std::function<bool(const FactSpec&)>& holds);

  const EventSpec& event(std::size_t i) const { return events_.at(i); }
  std::size_t size() const { return events_.size(); }
  bool fired(std::size_t i) const { return state_.at(i).fired; }
  /// Whether the event named `name` has fired (false for a name no event has). An event that
  /// fires marks itself before later events of the same step are checked, so an event waiting
  /// for an earlier one in scene order, with no delay, fires in the same step after it.
  bool fired(std::string_view name) const;

 private:
  struct State {
    bool fired = false;
    std::optional<double> fact_since;  // when the trigger fact was first seen true
  };
  std::vector<EventSpec> events_;
  std::vector<State> state_;
};

}  // namespace pabt::world
