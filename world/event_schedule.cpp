#include "world/event_schedule.hpp"

namespace pabt::world {

std::string_view event_kind_name(EventSpec::Kind kind) {
  using K = EventSpec::Kind;
  switch (kind) {
    case K::MoveObject:
      return "MoveObject";
    case K::TeleportObject:
      return "TeleportObject";
    case K::TakeHeldObject:
      return "TakeHeldObject";
    case K::AddObject:
      return "AddObject";
    case K::RemoveObject:
      return "RemoveObject";
    case K::StartMover:
      return "StartMover";
    case K::StopMover:
      return "StopMover";
    case K::SetBattery:
      return "SetBattery";
  }
  return "?";
}

EventSchedule::EventSchedule(std::vector<EventSpec> events)
    : events_(std::move(events)), state_(events_.size()) {}

bool EventSchedule::fired(std::string_view name) const {
  for (std::size_t i = 0; i < events_.size(); ++i)
    if (events_[i].name == name) return state_[i].fired;
  return false;
}

std::vector<std::size_t> EventSchedule::due(double time,
                                            const std::function<bool(const FactSpec&)>& holds) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < events_.size(); ++i) {
    State& s = state_[i];
    if (s.fired) continue;
    const EventSpec& e = events_[i];
    bool fire = false;
    if (e.at_time) {
      fire = time >= *e.at_time;
    } else if (e.when) {
      if (!s.fact_since && holds(*e.when)) s.fact_since = time;
      fire = s.fact_since && time >= *s.fact_since + e.delay;
    }
    if (fire) {
      s.fired = true;
      out.push_back(i);
    }
  }
  return out;
}

}  // namespace pabt::world
