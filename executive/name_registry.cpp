#include "executive/name_registry.hpp"

#include <algorithm>

#include "executive/message_text.hpp"
#include "executive/yaml_document.hpp"

namespace pabt::executive {

namespace {

bool accepts(NameType type, EntityKind kind) {
  switch (type) {
    case NameType::Object:
      return kind == EntityKind::Object || kind == EntityKind::AddedObject;
    case NameType::InitialObject:
      return kind == EntityKind::Object;
    case NameType::Region:
      return kind == EntityKind::Region;
    case NameType::Mover:
      return kind == EntityKind::Mover;
    case NameType::Place:
      return kind == EntityKind::Object || kind == EntityKind::AddedObject ||
             kind == EntityKind::Region || kind == EntityKind::Charger;
    case NameType::Event:
      return kind == EntityKind::Event;
    case NameType::Fault:
      return kind == EntityKind::Fault;
    case NameType::EventOrFault:
      return kind == EntityKind::Event || kind == EntityKind::Fault;
    case NameType::Arm:
    case NameType::Tag:
      break;
  }
  return false;
}

const char* noun(NameType type) {
  switch (type) {
    case NameType::Object:
    case NameType::InitialObject:
      return "object";
    case NameType::Region:
      return "region";
    case NameType::Mover:
      return "mover";
    case NameType::Place:
      return "place";
    case NameType::Event:
      return "event";
    case NameType::Fault:
      return "fault";
    case NameType::EventOrFault:
      return "event or fault";
    case NameType::Arm:
      return "arm";
    case NameType::Tag:
      return "tag";
  }
  return "name";
}

// "the object", "the object added by event 'spawn'", ... for messages.
std::string describe(const NameRegistry::Definition& d) {
  switch (d.kind) {
    case EntityKind::Furniture:
      return "the furniture";
    case EntityKind::Object:
      return "the object";
    case EntityKind::AddedObject:
      return "the object added by event '" + d.defined_by + "'";
    case EntityKind::Region:
      return "the region";
    case EntityKind::Mover:
      return "the mover";
    case EntityKind::Charger:
      return "the charger";
    case EntityKind::Event:
      return "the event";
    case EntityKind::Fault:
      return "the fault";
  }
  return "the name";
}

}  // namespace

void NameRegistry::define(const std::string& name, EntityKind kind, const SourceMark& mark,
                          std::string defined_by) {
  if (const Definition* other = find(name)) {
    const bool object = other->kind == EntityKind::Object || other->kind == EntityKind::AddedObject;
    if (kind == EntityKind::AddedObject && object) return;
    fail(mark, "duplicate name '" + name + "' (already used by " + describe(*other) + " at line " +
                   std::to_string(other->mark.line) + ")");
  }
  definitions_.push_back({name, kind, mark, std::move(defined_by)});
}

void NameRegistry::add_tags(const std::vector<std::string>& tags) {
  for (const std::string& tag : tags) {
    if (std::find(tags_.begin(), tags_.end(), tag) == tags_.end()) tags_.push_back(tag);
  }
}

const NameRegistry::Definition* NameRegistry::find(const std::string& name) const {
  for (const Definition& d : definitions_) {
    if (d.name == name) return &d;
  }
  return nullptr;
}

void NameRegistry::check(NameType type, const std::string& name, const SourceMark& mark,
                         const std::string& label) const {
  // Every message is about the key that holds the name.
  const auto reject = [&](const std::string& message) {
    fail(mark, label.empty() ? message : label + ": " + message);
  };
  if (type == NameType::Arm) {
    if (!arms_ || std::find(arms_->begin(), arms_->end(), name) != arms_->end()) return;
    reject("unknown arm '" + name + "'" + did_you_mean(name, *arms_) +
           "; the robot's arms: " + join(*arms_));
  }
  if (type == NameType::Tag) {
    if (std::find(tags_.begin(), tags_.end(), name) != tags_.end()) return;
    reject("unknown tag '" + name + "'" + did_you_mean(name, tags_) + ": no object has it");
  }
  const Definition* d = find(name);
  if (d != nullptr && accepts(type, d->kind)) return;
  if (d != nullptr && type == NameType::InitialObject && d->kind == EntityKind::AddedObject) {
    reject("'" + name + "' is not there at the start: event '" + d->defined_by + "' adds it later");
  }
  if (d != nullptr) {
    const std::string wanted = noun(type);
    const bool vowel = wanted.front() == 'o' || wanted.front() == 'e';
    reject("'" + name + "' is " + describe(*d) + " defined at line " +
           std::to_string(d->mark.line) + ", not " + (vowel ? "an " : "a ") + wanted);
  }
  std::vector<std::string> candidates;
  for (const Definition& def : definitions_) {
    if (accepts(type, def.kind)) candidates.push_back(def.name);
  }
  std::string message =
      "unknown " + std::string(noun(type)) + " '" + name + "'" + did_you_mean(name, candidates);
  if (type == NameType::Place) message += ": a place is an object, a region or the charger";
  reject(message);
}

std::vector<std::pair<std::string, SourceMark>> NameRegistry::marks() const {
  std::vector<std::pair<std::string, SourceMark>> out;
  for (const Definition& d : definitions_)
    out.emplace_back(d.name, d.mark);
  return out;
}

}  // namespace pabt::executive
