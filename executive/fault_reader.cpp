#include <algorithm>

#include "executive/literal_reader.hpp"
#include "executive/message_text.hpp"
#include "executive/section_readers.hpp"
#include "executive/value_ranges.hpp"

namespace pabt::executive {

namespace {

const std::vector<std::string> kFaultKinds = {"action_fails", "arm_breaks", "slip"};

// The template and the arguments of an action pattern ("Place(left, cube, goal_zone#1)") must
// exist: a fault naming an action that no run can start never fires, silently.
void check_action_names(LoadContext& ctx, const Item& action, const std::string& text) {
  const std::size_t open = text.find('(');
  const std::string name = text.substr(0, open);
  const auto& templates = ctx.options.action_templates;
  if (!templates.empty() && name.find('*') == std::string::npos &&
      std::find(templates.begin(), templates.end(), name) == templates.end()) {
    fail(ctx.yaml.document().mark_inside(action.node, 0),
         action.label + ": unknown action '" + name + "'" + did_you_mean(name, templates) +
             "; the actions are " + join(templates));
  }
  if (open == std::string::npos) return;
  std::size_t start = open + 1;
  while (start < text.size()) {
    std::size_t end = text.find_first_of(",)", start);
    if (end == std::string::npos) end = text.size();
    std::string arg = text.substr(start, end - start);
    const std::size_t offset = start + arg.find_first_not_of(' ');
    arg.erase(0, arg.find_first_not_of(' '));
    arg.erase(arg.find_last_not_of(' ') + 1);
    arg = arg.substr(0, arg.find('#'));  // region#2: a placement in the region
    if (!arg.empty() && arg.find('*') == std::string::npos) {
      const SourceMark mark = ctx.yaml.document().mark_inside(action.node, offset);
      ctx.deferred_checks.push_back([&ctx, arg, mark, label = action.label] {
        const auto& arms = ctx.names.arms();
        if (ctx.names.find(arg) != nullptr || !arms ||
            std::find(arms->begin(), arms->end(), arg) != arms->end())
          return;
        fail(mark, label + ": unknown name '" + arg +
                       "': not an object, region, mover or arm of this scenario");
      });
    }
    start = end + 1;
  }
}

void read_action_fails(LoadContext& ctx, const Item& item, world::FaultSpec& fault) {
  const YamlReader& yaml = ctx.yaml;
  fault.kind = world::FaultSpec::Kind::ActionFails;
  const Mapping m = yaml.mapping(item, "in action_fails", {"action", "on_attempt", "probability"});
  const Item action = m.require("action");
  read_action_pattern(ctx, action);  // for its syntax check
  fault.action = yaml.text(action);
  check_action_names(ctx, action, fault.action);
  const auto on_attempt = m.get("on_attempt");
  const auto probability = m.get("probability");
  if (on_attempt && probability) {
    fail(m.key_mark("probability"), "action_fails takes 'on_attempt' or 'probability', not both");
  }
  if (!on_attempt && !probability) {
    fail(m.mark(),
         "action_fails needs 'on_attempt: N' (the N-th attempt fails) or "
         "'probability: P' (each attempt fails with P)");
  }
  if (on_attempt) fault.on_attempt = static_cast<int>(yaml.integer(*on_attempt, 1, kMaxFaultCount));
  if (probability) fault.probability = yaml.number(*probability, Bound::UnitInterval);
}

void read_arm_breaks(LoadContext& ctx, const Item& item, world::FaultSpec& fault) {
  fault.kind = world::FaultSpec::Kind::ArmBreaks;
  const Mapping m = ctx.yaml.mapping(item, "in arm_breaks", {"arm", "at"});
  fault.arm = ctx.reference(m.require("arm"), NameType::Arm);
  if (const auto v = m.get("at")) fault.at_time = ctx.yaml.number(*v, Bound::NonNegative);
}

void read_slip(LoadContext& ctx, const Item& item, world::FaultSpec& fault) {
  const YamlReader& yaml = ctx.yaml;
  fault.kind = world::FaultSpec::Kind::Slip;
  const Mapping m = yaml.mapping(item, "in slip", {"object", "after", "count"});
  if (const auto v = m.get("object")) fault.object = ctx.reference(*v, NameType::Object);
  if (const auto v = m.get("after")) fault.after_seconds = yaml.number(*v, Bound::NonNegative);
  if (const auto v = m.get("count"))
    fault.count = static_cast<int>(yaml.integer(*v, 1, kMaxFaultCount));
}

world::FaultSpec read_fault(LoadContext& ctx, const Item& item) {
  const Mapping m =
      ctx.yaml.mapping(item, "in fault", {"name", "action_fails", "arm_breaks", "slip"});
  world::FaultSpec fault;
  fault.name = ctx.define(m.require("name"), EntityKind::Fault);
  std::optional<std::string> kind;
  for (const std::string& key : m.keys()) {
    if (std::find(kFaultKinds.begin(), kFaultKinds.end(), key) == kFaultKinds.end()) continue;
    if (kind) {
      fail(m.key_mark(key), "fault '" + fault.name + "' is one fault: '" + *kind + "' and '" + key +
                                "' cannot be combined (use two faults)");
    }
    kind = key;
  }
  if (!kind) {
    fail(m.mark(), "fault '" + fault.name + "' needs a kind: action_fails, arm_breaks or slip");
  }
  const Item body = *m.get(*kind);
  if (*kind == "action_fails") read_action_fails(ctx, body, fault);
  if (*kind == "arm_breaks") read_arm_breaks(ctx, body, fault);
  if (*kind == "slip") read_slip(ctx, body, fault);
  return fault;
}

}  // namespace

std::vector<world::FaultSpec> read_faults(LoadContext& ctx, const Item& item) {
  std::vector<world::FaultSpec> out;
  for (const Item& element : ctx.yaml.sequence(item))
    out.push_back(read_fault(ctx, element));
  return out;
}

}  // namespace pabt::executive
