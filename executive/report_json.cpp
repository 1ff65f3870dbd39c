// The run report's JSON (docs/report-format.md, docs/report.schema.json), both directions in
// one place: each part has a `to_json` and a `from_json` side by side (nlohmann-json finds
// them by argument-dependent lookup), so a field renamed on one side and not the other fails
// the round-trip test (tests/executive/report_json_test.cpp) instead of reading as zero.
//
// Reading is strict: a field the format always has must be there (`at` throws naming it);
// the optional ones (docs/report-format.md says which) are read when present.

#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "executive/run_report.hpp"

namespace pabt::executive {

using Json = nlohmann::ordered_json;

namespace {

Outcome outcome_from_string(const std::string& s) {
  for (Outcome o :
       {Outcome::GoalReached, Outcome::Unachievable, Outcome::TimeLimit, Outcome::Livelock}) {
    if (to_string(o) == s) return o;
  }
  throw std::runtime_error("unknown outcome '" + s + "'");
}

ActionEvent::Kind action_kind_from_string(const std::string& s) {
  for (ActionEvent::Kind k : {ActionEvent::Kind::Started, ActionEvent::Kind::Succeeded,
                              ActionEvent::Kind::Failed, ActionEvent::Kind::Halted}) {
    if (to_string(k) == s) return k;
  }
  throw std::runtime_error("unknown action event kind '" + s + "'");
}

// A literal as the report writes it (Literal::to_string); the empty text is the empty literal
// (a plan that did not fail names no goal). Not planner::parse_literal: the names of places
// the domain binds may hold parentheses and commas of their own (`robot_at(push(ball))`), so
// the arguments are split at the commas outside nested parentheses.
planner::Literal literal_from_string(const std::string& text) {
  planner::Literal l;
  const std::size_t open = text.find('(');
  if (open == std::string::npos) {
    l.predicate = text;
    return l;
  }
  if (open == 0 || text.back() != ')') throw std::runtime_error("'" + text + "' is not a literal");
  l.predicate = text.substr(0, open);
  int depth = 0;
  std::string arg;
  for (std::size_t i = open + 1; i + 1 < text.size(); ++i) {
    const char c = text[i];
    if (c == ',' && depth == 0) {
      l.args.push_back(arg);
      arg.clear();
      if (i + 1 < text.size() && text[i + 1] == ' ') ++i;
      continue;
    }
    if (c == '(') ++depth;
    if (c == ')' && --depth < 0) throw std::runtime_error("'" + text + "' is not a literal");
    arg += c;
  }
  if (depth != 0) throw std::runtime_error("'" + text + "' is not a literal");
  l.args.push_back(arg);
  return l;
}

// `value` of `j` when the optional field `key` is there; else `value` is left as it is.
template <typename T>
void read_optional(const Json& j, const char* key, T& value) {
  if (const auto it = j.find(key); it != j.end()) it->get_to(value);
}

// A part whose fields are all required and plain is described once, by a function that names
// each field with its key, `fields(field, part)`: `write_fields` and `read_fields` run it with
// the direction's `field`, so a key cannot differ between writing and reading.
template <typename Part, typename Fields>
void write_fields(Json& j, const Part& part, Fields fields) {
  j = Json::object();
  fields([&](const char* key, const auto& value) { j[key] = value; }, part);
}
template <typename Part, typename Fields>
void read_fields(const Json& j, Part& part, Fields fields) {
  fields([&](const char* key, auto& value) { j.at(key).get_to(value); }, part);
}

constexpr auto kUndoneConditionFields = [](auto&& field, auto& u) {
  field("condition", u.condition);
  field("achieved_by", u.achieved_by);
  field("undone_by", u.undone_by);
  field("t", u.time);
};

constexpr auto kCycleFields = [](auto&& field, auto& c) {
  field("actions", c.actions);
  field("repeats", c.repeats);
  field("since", c.since);
  field("planner_calls", c.refinements);
  field("undone", c.undone);
};

constexpr auto kPlanningStepFields = [](auto&& field, auto& s) {
  field("t", s.time);
  field("planner_call_cpu_seconds", s.planner_calls.cpu_seconds);
  field("action_start_cpu_seconds", s.action_starts.cpu_seconds);
  field("planner_call_collision_checks", s.planner_calls.work.collision_checks);
  field("planner_call_ik_solves", s.planner_calls.work.ik_solves);
  field("action_start_collision_checks", s.action_starts.work.collision_checks);
  field("action_start_ik_solves", s.action_starts.work.ik_solves);
};

}  // namespace

void to_json(Json& j, const UndoneCondition& u) {
  write_fields(j, u, kUndoneConditionFields);
}
void from_json(const Json& j, UndoneCondition& u) {
  read_fields(j, u, kUndoneConditionFields);
}

void to_json(Json& j, const CycleReport& c) {
  write_fields(j, c, kCycleFields);
}
void from_json(const Json& j, CycleReport& c) {
  read_fields(j, c, kCycleFields);
}

void to_json(Json& j, const PlanningStep& s) {
  write_fields(j, s, kPlanningStepFields);
}
void from_json(const Json& j, PlanningStep& s) {
  read_fields(j, s, kPlanningStepFields);
}

void to_json(Json& j, const ActionEvent& a) {
  j = {{"t", a.time}, {"kind", to_string(a.kind)}, {"action", a.action}};
  if (!a.reason.empty()) j["reason"] = a.reason;
  if (a.goal_achieved) j["goal_achieved"] = true;
}
void from_json(const Json& j, ActionEvent& a) {
  j.at("t").get_to(a.time);
  a.kind = action_kind_from_string(j.at("kind").get<std::string>());
  j.at("action").get_to(a.action);
  read_optional(j, "reason", a.reason);
  read_optional(j, "goal_achieved", a.goal_achieved);
}

}  // namespace pabt::executive

namespace pabt::world {

void to_json(executive::Json& j, const Report& w) {
  j = {{"t", w.time},
       {"type", to_string(w.type)},
       {"name", w.name},
       {"kind", w.kind},
       {"description", w.description}};
}
void from_json(const executive::Json& j, Report& w) {
  j.at("t").get_to(w.time);
  const std::string type = j.at("type").get<std::string>();
  if (type != to_string(Report::Type::Event) && type != to_string(Report::Type::Fault))
    throw std::runtime_error("unknown world event type '" + type + "'");
  w.type = type == to_string(Report::Type::Event) ? Report::Type::Event : Report::Type::Fault;
  j.at("name").get_to(w.name);
  j.at("kind").get_to(w.kind);
  j.at("description").get_to(w.description);
}

}  // namespace pabt::world

namespace pabt::planner::manipulation {

namespace {

constexpr auto kMotionFields = [](auto&& field, auto& m) {
  field("base_plans", m.base_plans);
  field("arm_plans", m.arm_plans);
  field("failed_plans", m.failed_plans);
  field("timed_out_plans", m.timed_out_plans);
  field("ik_queries", m.ik_queries);
  field("cpu_seconds", m.planning_cpu_seconds);
  field("all_planning_collision_checks", m.planning_work.collision_checks);
  field("all_planning_ik_solves", m.planning_work.ik_solves);
};

}  // namespace

void to_json(executive::Json& j, const MotionStats& m) {
  executive::write_fields(j, m, kMotionFields);
}
void from_json(const executive::Json& j, MotionStats& m) {
  executive::read_fields(j, m, kMotionFields);
}

}  // namespace pabt::planner::manipulation

namespace pabt::executive {

void to_json(Json& j, const RefinementRecord& rec) {
  const planner::RefineResult& r = rec.result;
  j = {{"t", rec.time}, {"cpu_seconds", r.cpu_seconds}};
  switch (r.kind) {
    case planner::RefineResult::Kind::Expanded:
      j["kind"] = "expanded";
      j["condition"] = r.expansion->condition.to_string();
      j["alternatives"] = r.expansion->alternatives;
      j["conflict"] = r.expansion->conflict.has_value();
      if (r.expansion->refreshed) j["refreshed"] = true;
      break;
    case planner::RefineResult::Kind::Resampled:
      j["kind"] = "resampled";
      j["action"] = r.action;
      break;
    case planner::RefineResult::Kind::Retried:
      j["kind"] = "retried";
      j["action"] = r.action;
      break;
    case planner::RefineResult::Kind::Unachievable:
      j["kind"] = "unachievable";
      j["condition"] = r.condition.to_string();
      j["reason"] = r.reason;
      break;
  }
}
void from_json(const Json& j, RefinementRecord& rec) {
  planner::RefineResult& r = rec.result;
  j.at("t").get_to(rec.time);
  j.at("cpu_seconds").get_to(r.cpu_seconds);
  const std::string kind = j.at("kind").get<std::string>();
  if (kind == "expanded") {
    r.kind = planner::RefineResult::Kind::Expanded;
    planner::ExpansionReport& e = r.expansion.emplace();
    e.condition = literal_from_string(j.at("condition").get<std::string>());
    j.at("alternatives").get_to(e.alternatives);
    // The report says whether there was a conflict, not which.
    if (j.at("conflict").get<bool>()) e.conflict.emplace();
    read_optional(j, "refreshed", e.refreshed);
  } else if (kind == "resampled" || kind == "retried") {
    r.kind = kind == "resampled" ? planner::RefineResult::Kind::Resampled
                                 : planner::RefineResult::Kind::Retried;
    j.at("action").get_to(r.action);
  } else if (kind == "unachievable") {
    r.kind = planner::RefineResult::Kind::Unachievable;
    r.condition = literal_from_string(j.at("condition").get<std::string>());
    j.at("reason").get_to(r.reason);
  } else {
    throw std::runtime_error("unknown refinement kind '" + kind + "'");
  }
}

void to_json(Json& j, const PlanRecord& p) {
  j = {{"t", p.time},
       {"reason", p.reason},
       {"found", p.found},
       {"length", p.steps.size()},
       {"cost", p.cost},
       {"steps", p.steps},
       {"expansions", p.instantiations},
       {"expanded_nodes", p.expanded_nodes},
       {"generated_nodes", p.generated_nodes},
       {"cpu_seconds", p.cpu_seconds}};
  if (!p.found) {
    j["failed_goal"] = p.failed_goal.to_string();
    j["failure"] = p.failure;
  }
}
void from_json(const Json& j, PlanRecord& p) {
  j.at("t").get_to(p.time);
  j.at("reason").get_to(p.reason);
  j.at("found").get_to(p.found);
  j.at("cost").get_to(p.cost);
  j.at("steps").get_to(p.steps);
  if (j.at("length").get<std::size_t>() != p.steps.size())
    throw std::runtime_error("a plan's length is not the number of its steps");
  j.at("expansions").get_to(p.instantiations);
  j.at("expanded_nodes").get_to(p.expanded_nodes);
  j.at("generated_nodes").get_to(p.generated_nodes);
  j.at("cpu_seconds").get_to(p.cpu_seconds);
  if (!p.found) {
    p.failed_goal = literal_from_string(j.at("failed_goal").get<std::string>());
    j.at("failure").get_to(p.failure);
  }
}

void to_json(Json& j, const RunReport& r) {
  j = Json::object();
  j["scenario"] = r.scenario;
  j["file"] = r.file.string();
  j["seed"] = r.seed;
  j["executive"] = r.executive;
  j["full_plans"] = r.full_plans;
  j["outcome"] = to_string(r.outcome);
  if (r.unachievable_condition) {
    j["unachievable"] = {{"condition", r.unachievable_condition->to_string()},
                         {"reason", r.unachievable_reason}};
  }
  if (!r.failure_class.empty()) j["failure_class"] = r.failure_class;
  if (!r.end_cause.empty()) j["end_cause"] = r.end_cause;
  if (r.livelock) j["livelock"] = *r.livelock;
  if (!r.cycles_resolved.empty()) j["cycles_resolved"] = r.cycles_resolved;
  j["sim_time"] = r.sim_time;
  j["wall_seconds"] = r.wall_seconds;
  j["ticks"] = r.ticks;
  j["expansions"] = r.planner.expansions;
  j["conflicts"] = r.planner.conflicts;
  j["priority_moves"] = r.planner.priority_moves;
  j["resamples"] = r.planner.resamples;
  j["retries"] = r.planner.retries;
  j["all_planning_cpu_seconds"] = r.all_planning().cpu_seconds;
  j["planner_call_cpu_seconds"] = r.planner_calls.cpu_seconds;
  j["action_start_cpu_seconds"] = r.action_starts.cpu_seconds;
  j["planning_steps"] = r.planning_steps;
  j["motion"] = r.motion;
  j["halts"] = r.halts;
  j["tree_nodes"] = r.tree_nodes;
  j["actions"] = r.actions;
  j["world_events"] = r.world_events;
  j["refinements"] = r.refinements;
  if (r.executive == "replan") j["plans"] = r.plans;
  auto& dots = j["dot_files"] = Json::array();
  for (const auto& d : r.dot_files)
    dots.push_back(d.string());
}

void from_json(const Json& j, RunReport& r) {
  j.at("scenario").get_to(r.scenario);
  r.file = j.at("file").get<std::string>();
  j.at("seed").get_to(r.seed);
  j.at("executive").get_to(r.executive);
  j.at("full_plans").get_to(r.full_plans);
  r.outcome = outcome_from_string(j.at("outcome").get<std::string>());
  if (const auto u = j.find("unachievable"); u != j.end()) {
    r.unachievable_condition = literal_from_string(u->at("condition").get<std::string>());
    u->at("reason").get_to(r.unachievable_reason);
  }
  read_optional(j, "failure_class", r.failure_class);
  read_optional(j, "end_cause", r.end_cause);
  if (const auto l = j.find("livelock"); l != j.end()) r.livelock = l->get<CycleReport>();
  read_optional(j, "cycles_resolved", r.cycles_resolved);
  j.at("sim_time").get_to(r.sim_time);
  j.at("wall_seconds").get_to(r.wall_seconds);
  j.at("ticks").get_to(r.ticks);
  j.at("expansions").get_to(r.planner.expansions);
  j.at("conflicts").get_to(r.planner.conflicts);
  j.at("priority_moves").get_to(r.planner.priority_moves);
  j.at("resamples").get_to(r.planner.resamples);
  j.at("retries").get_to(r.planner.retries);
  j.at("planner_call_cpu_seconds").get_to(r.planner_calls.cpu_seconds);
  j.at("action_start_cpu_seconds").get_to(r.action_starts.cpu_seconds);
  // The total is the sum of the two parts; read, it is only checked to be there.
  static_cast<void>(j.at("all_planning_cpu_seconds").get<double>());
  j.at("planning_steps").get_to(r.planning_steps);
  j.at("motion").get_to(r.motion);
  // The work totals are the steps' sums (counts add up exactly): the planner's calls', and the
  // rest of the domain's planning, the actions'.
  for (const PlanningStep& s : r.planning_steps)
    r.planner_calls.work += s.planner_calls.work;
  r.action_starts.work = r.motion.planning_work - r.planner_calls.work;
  j.at("halts").get_to(r.halts);
  j.at("tree_nodes").get_to(r.tree_nodes);
  j.at("actions").get_to(r.actions);
  j.at("world_events").get_to(r.world_events);
  j.at("refinements").get_to(r.refinements);
  if (r.executive == "replan") j.at("plans").get_to(r.plans);
  for (const std::string& d : j.at("dot_files").get<std::vector<std::string>>())
    r.dot_files.emplace_back(d);
}

std::string to_json(const RunReport& report) {
  return Json(report).dump(2) + "\n";
}

RunReport report_from_json(std::string_view text) {
  const Json j = Json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object()) throw std::runtime_error("the run report is not a JSON object");
  try {
    return j.get<RunReport>();
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("the run report: ") + e.what());
  }
}

}  // namespace pabt::executive
