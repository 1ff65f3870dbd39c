#include <algorithm>

#include "executive/message_text.hpp"
#include "executive/section_readers.hpp"
#include "executive/yaml_scalars.hpp"

namespace pabt::executive {

namespace {

// The key that says which fact a `when:` is, and the other keys that fact may have.
struct FactForm {
  const char* key;
  world::FactSpec::Kind kind;
  std::vector<std::string> modifiers;
};

const std::vector<FactForm>& fact_forms() {
  using K = world::FactSpec::Kind;
  static const std::vector<FactForm> forms = {
      {"holding", K::Holding, {"arm"}},          {"in_region", K::InRegion, {"object"}},
      {"robot_in_region", K::RobotInRegion, {}}, {"robot_near", K::RobotNear, {"distance"}},
      {"battery_below", K::BatteryBelow, {}},    {"mover_at", K::MoverAt, {"waypoint"}},
      {"event_fired", K::EventFired, {}},
  };
  return forms;
}

world::FactSpec read_fact(LoadContext& ctx, const Item& item, const std::string& owner) {
  const YamlReader& yaml = ctx.yaml;
  std::vector<std::string> kinds;
  for (const FactForm& f : fact_forms())
    kinds.push_back(f.key);
  std::vector<std::string> allowed = kinds;
  for (const char* modifier : {"arm", "object", "distance", "waypoint"})
    allowed.push_back(modifier);
  const Mapping m = yaml.mapping(item, "in a 'when' fact", allowed);

  const FactForm* form = nullptr;
  for (const std::string& key : m.keys()) {
    for (const FactForm& f : fact_forms()) {
      if (key != f.key) continue;
      if (form != nullptr) {
        fail(m.key_mark(key), "a 'when' fact is one fact: '" + std::string(form->key) + "' and '" +
                                  key + "' cannot be combined (use two events)");
      }
      form = &f;
    }
  }
  if (form == nullptr) fail(m.mark(), "when: expected a fact, one of: " + join(kinds));
  for (const std::string& key : m.keys()) {
    if (key == form->key) continue;
    if (std::find(form->modifiers.begin(), form->modifiers.end(), key) == form->modifiers.end()) {
      fail(m.key_mark(key),
           "'" + key + "' does not apply to a '" + form->key + "' fact" +
               (form->modifiers.empty() ? std::string(" (it has no other keys)")
                                        : " (it may have: " + join(form->modifiers) + ")"));
    }
  }

  world::FactSpec fact;
  fact.kind = form->kind;
  const Item value = *m.get(form->key);
  using K = world::FactSpec::Kind;
  switch (form->kind) {
    case K::Holding:
      fact.object = ctx.reference(value, NameType::Object);
      if (const auto v = m.get("arm")) fact.arm = ctx.reference(*v, NameType::Arm);
      break;
    case K::InRegion:
      fact.region = ctx.reference(value, NameType::Region);
      fact.object = ctx.reference(m.require("object"), NameType::Object);
      break;
    case K::RobotInRegion:
      fact.region = ctx.reference(value, NameType::Region);
      break;
    case K::RobotNear:
      fact.object = ctx.reference(value, NameType::Object);
      if (const auto v = m.get("distance")) fact.distance = yaml.number(*v, Bound::Positive);
      break;
    case K::BatteryBelow:
      fact.value = yaml.number(value, Bound::NonNegative);
      break;
    case K::EventFired:
      fact.event = ctx.reference(value, NameType::Event);
      ctx.event_waits.emplace_back(owner, fact.event, value.mark);
      break;
    case K::MoverAt: {
      fact.object = ctx.reference(value, NameType::Mover);
      const Item waypoint = m.require("waypoint");
      const std::int64_t index = yaml.integer(waypoint, 0);
      fact.value = static_cast<double>(index);
      // The mover may be defined after this event's section was read: check at the end.
      ctx.deferred_checks.push_back([&ctx, waypoint, index, mover = fact.object] {
        const auto it = ctx.mover_waypoints.find(mover);
        if (it == ctx.mover_waypoints.end()) return;  // an unknown mover is reported already
        if (static_cast<std::size_t>(index) >= it->second) {
          ctx.yaml.fail(waypoint, "mover '" + mover + "' has waypoints 0 to " +
                                      std::to_string(it->second - 1) + ", got " +
                                      std::to_string(index));
        }
      });
      break;
    }
  }
  return fact;
}

const std::vector<std::string> kPayloads = {"move_object", "teleport_object", "take_held_object",
                                            "add_object",  "remove_object",   "start_mover",
                                            "stop_mover",  "set_battery"};

void read_payload(LoadContext& ctx, const std::string& kind, const Item& item,
                  world::EventSpec& event, double battery_capacity, ObjectTags& tags) {
  const YamlReader& yaml = ctx.yaml;
  using K = world::EventSpec::Kind;
  if (kind == "move_object") {
    event.kind = K::MoveObject;
    const Mapping m =
        yaml.mapping(item, "in move_object", {"object", "position", "yaw", "duration"});
    event.target = ctx.reference(m.require("object"), NameType::Object);
    event.position = yaml.vec3(m.require("position"));
    if (const auto v = m.get("yaw")) event.yaw = yaml.number(*v);
    if (const auto v = m.get("duration")) event.duration = yaml.number(*v, Bound::Positive);
  } else if (kind == "teleport_object") {
    event.kind = K::TeleportObject;
    const Mapping m = yaml.mapping(item, "in teleport_object", {"object", "position", "yaw"});
    event.target = ctx.reference(m.require("object"), NameType::Object);
    event.position = yaml.vec3(m.require("position"));
    if (const auto v = m.get("yaw")) event.yaw = yaml.number(*v);
  } else if (kind == "take_held_object") {
    event.kind = K::TakeHeldObject;
    const Mapping m = yaml.mapping(item, "in take_held_object", {"object", "position", "velocity"});
    if (const auto v = m.get("object")) event.target = ctx.reference(*v, NameType::Object);
    event.position = yaml.vec3(m.require("position"));
    if (const auto v = m.get("velocity")) event.velocity = yaml.vec3(*v);
  } else if (kind == "add_object") {
    event.kind = K::AddObject;
    event.new_object = read_object(ctx, item, tags, event.name);
    const NameRegistry::Definition* first = ctx.names.find(event.new_object.name);
    if (first->kind == EntityKind::Object || first->defined_by != event.name) {
      ctx.deferred_checks.push_back([&ctx, item, name = event.new_object.name] {
        if (ctx.removed_objects.contains(name)) return;
        ctx.yaml.fail(item, "an object named '" + name +
                                "' is in the world and no event removes it: give the new object "
                                "another name, or remove '" +
                                name + "' first with a remove_object event");
      });
    }
  } else if (kind == "remove_object") {
    event.kind = K::RemoveObject;
    yaml.each_option(item, [&](const Item& option) {
      ctx.removed_objects.insert(yaml.name(option));
      return std::string();
    });
    event.target = ctx.reference(item, NameType::Object);
  } else if (kind == "start_mover" || kind == "stop_mover") {
    event.kind = kind == "start_mover" ? K::StartMover : K::StopMover;
    event.target = ctx.reference(item, NameType::Mover);
  } else {
    event.kind = K::SetBattery;
    event.value = yaml.number(item, Bound::NonNegative);
    if (event.value > battery_capacity) {
      yaml.fail(item, "must be <= the battery capacity (" + format_number(battery_capacity) +
                          "), got " + format_number(event.value));
    }
  }
}

world::EventSpec read_event(LoadContext& ctx, const Item& item, double battery_capacity,
                            ObjectTags& tags) {
  const YamlReader& yaml = ctx.yaml;
  std::vector<std::string> allowed = {"name", "at", "when", "delay"};
  allowed.insert(allowed.end(), kPayloads.begin(), kPayloads.end());
  const Mapping m = yaml.mapping(item, "in event", allowed);
  world::EventSpec event;
  event.name = ctx.define(m.require("name"), EntityKind::Event);

  const auto at = m.get("at");
  const auto when = m.get("when");
  if (at && when) {
    fail(m.key_mark("when"), "event '" + event.name + "' has both 'at' and 'when': give one");
  }
  if (!at && !when) {
    fail(m.mark(), "event '" + event.name + "' needs a trigger: 'at: SECONDS' or 'when: FACT'");
  }
  if (at) event.at_time = yaml.number(*at, Bound::NonNegative);
  if (when) event.when = read_fact(ctx, *when, event.name);
  if (const auto delay = m.get("delay")) {
    if (!when) fail(m.key_mark("delay"), "'delay' applies to a 'when' trigger only");
    event.delay = yaml.number(*delay, Bound::NonNegative);
  }

  std::optional<std::string> payload;
  for (const std::string& key : m.keys()) {
    if (std::find(kPayloads.begin(), kPayloads.end(), key) == kPayloads.end()) continue;
    if (payload) {
      fail(m.key_mark(key), "event '" + event.name + "' does one thing: '" + *payload + "' and '" +
                                key + "' cannot be combined (use two events)");
    }
    payload = key;
  }
  if (!payload) {
    fail(m.mark(), "event '" + event.name + "' does nothing: give one of " + join(kPayloads));
  }
  read_payload(ctx, *payload, *m.get(*payload), event, battery_capacity, tags);
  return event;
}

// An event triggered by another event's firing waits for it; each event has one trigger, so
// the waits form chains, and a chain that comes back to its start never fires.
void check_event_waits(const LoadContext& ctx) {
  std::map<std::string, std::string> waits_for;
  for (const auto& [event, other, mark] : ctx.event_waits)
    waits_for[event] = other;
  for (const auto& [event, other, mark] : ctx.event_waits) {
    std::vector<std::string> chain = {event};
    std::string at = other;
    while (at != event && chain.size() <= waits_for.size()) {
      chain.push_back(at);
      const auto next = waits_for.find(at);
      if (next == waits_for.end()) break;  // the chain ends at an event with its own trigger
      at = next->second;
    }
    if (at != event) continue;
    if (chain.size() == 1) fail(mark, "event '" + event + "' waits for itself: it can never fire");
    std::string text = "event '" + event + "' waits for '" + chain[1] + "'";
    for (std::size_t k = 1; k < chain.size(); ++k)
      text += ", '" + chain[k] + "' for '" + chain[(k + 1) % chain.size()] + "'";
    fail(mark, text + ": none of them can fire");
  }
}

}  // namespace

std::vector<world::EventSpec> read_events(LoadContext& ctx, const Item& item,
                                          double battery_capacity, ObjectTags& tags) {
  std::vector<world::EventSpec> out;
  for (const Item& element : ctx.yaml.sequence(item))
    out.push_back(read_event(ctx, element, battery_capacity, tags));
  ctx.deferred_checks.push_back([&ctx] { check_event_waits(ctx); });
  return out;
}

}  // namespace pabt::executive
