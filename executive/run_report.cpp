#include "executive/run_report.hpp"

#include <nlohmann/json.hpp>

namespace pabt::executive {

std::string_view to_string(Outcome o) {
  switch (o) {
    case Outcome::GoalReached:
      return "goal_reached";
    case Outcome::Unachievable:
      return "unachievable";
    case Outcome::TimeLimit:
      return "time_limit";
    case Outcome::Livelock:
      return "livelock";
  }
  return "?";
}

std::string_view to_string(ActionEvent::Kind k) {
  switch (k) {
    case ActionEvent::Kind::Started:
      return "started";
    case ActionEvent::Kind::Succeeded:
      return "succeeded";
    case ActionEvent::Kind::Failed:
      return "failed";
    case ActionEvent::Kind::Halted:
      return "halted";
  }
  return "?";
}

std::string to_json(const RunReport& r) {
  nlohmann::ordered_json j;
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
  const auto cycle_json = [](const CycleReport& c) {
    nlohmann::ordered_json undone = nlohmann::ordered_json::array();
    for (const auto& u : c.undone)
      undone.push_back({{"condition", u.condition},
                        {"achieved_by", u.achieved_by},
                        {"undone_by", u.undone_by},
                        {"t", u.time}});
    return nlohmann::ordered_json{{"actions", c.actions},
                                  {"repeats", c.repeats},
                                  {"since", c.since},
                                  {"planner_calls", c.refinements},
                                  {"undone", std::move(undone)}};
  };
  if (r.livelock) j["livelock"] = cycle_json(*r.livelock);
  if (!r.cycles_resolved.empty()) {
    auto& resolved = j["cycles_resolved"] = nlohmann::ordered_json::array();
    for (const auto& c : r.cycles_resolved)
      resolved.push_back(cycle_json(c));
  }
  j["sim_time"] = r.sim_time;
  j["wall_seconds"] = r.wall_seconds;
  j["ticks"] = r.ticks;
  j["expansions"] = r.planner.expansions;
  j["conflicts"] = r.planner.conflicts;
  j["priority_moves"] = r.planner.priority_moves;
  j["resamples"] = r.planner.resamples;
  j["retries"] = r.planner.retries;
  j["planning_cpu_seconds"] = r.planning_cpu_seconds();
  auto& cpu_steps = j["planning_cpu_steps"] = nlohmann::ordered_json::array();
  for (const auto& step : r.planning_cpu_steps)
    cpu_steps.push_back({{"t", step.time},
                         {"planner_seconds", step.planner_seconds},
                         {"action_motion_seconds", step.action_motion_seconds},
                         {"planner_collision_checks", step.planner_work.collision_checks},
                         {"planner_ik_solves", step.planner_work.ik_solves},
                         {"action_collision_checks", step.action_motion_work.collision_checks},
                         {"action_ik_solves", step.action_motion_work.ik_solves}});
  j["motion"] = {{"base_plans", r.motion.base_plans},
                 {"arm_plans", r.motion.arm_plans},
                 {"failed_plans", r.motion.failed_plans},
                 {"timed_out_plans", r.motion.timed_out_plans},
                 {"ik_queries", r.motion.ik_queries},
                 {"cpu_seconds", r.motion.planning_cpu_seconds},
                 {"planning_collision_checks", r.motion.planning_work.collision_checks},
                 {"planning_ik_solves", r.motion.planning_work.ik_solves}};
  j["halts"] = r.halts;
  j["tree_nodes"] = r.tree_nodes;
  auto& actions = j["actions"] = nlohmann::ordered_json::array();
  for (const auto& a : r.actions) {
    nlohmann::ordered_json e{{"t", a.time}, {"kind", to_string(a.kind)}, {"action", a.action}};
    if (!a.reason.empty()) e["reason"] = a.reason;
    if (a.goal_achieved) e["goal_achieved"] = true;
    actions.push_back(std::move(e));
  }
  auto& world = j["world_events"] = nlohmann::ordered_json::array();
  for (const auto& w : r.world_events) {
    world.push_back({{"t", w.time},
                     {"type", world::to_string(w.type)},
                     {"name", w.name},
                     {"kind", w.kind},
                     {"description", w.description}});
  }
  auto& refinements = j["refinements"] = nlohmann::ordered_json::array();
  for (const auto& rec : r.refinements) {
    nlohmann::ordered_json e{{"t", rec.time}, {"cpu_seconds", rec.result.cpu_seconds}};
    switch (rec.result.kind) {
      case planner::RefineResult::Kind::Expanded:
        e["kind"] = "expanded";
        e["condition"] = rec.result.expansion->condition.to_string();
        e["alternatives"] = rec.result.expansion->alternatives;
        e["conflict"] = rec.result.expansion->conflict.has_value();
        if (rec.result.expansion->refreshed) e["refreshed"] = true;
        break;
      case planner::RefineResult::Kind::Resampled:
        e["kind"] = "resampled";
        e["action"] = rec.result.action;
        break;
      case planner::RefineResult::Kind::Retried:
        e["kind"] = "retried";
        e["action"] = rec.result.action;
        break;
      case planner::RefineResult::Kind::Unachievable:
        e["kind"] = "unachievable";
        e["condition"] = rec.result.condition.to_string();
        e["reason"] = rec.result.reason;
        break;
    }
    refinements.push_back(std::move(e));
  }
  if (r.executive == "replan") {
    auto& plans = j["plans"] = nlohmann::ordered_json::array();
    for (const auto& p : r.plans) {
      nlohmann::ordered_json e{{"t", p.time},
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
        e["failed_goal"] = p.failed_goal.to_string();
        e["failure"] = p.failure;
      }
      plans.push_back(std::move(e));
    }
  }
  auto& dots = j["dot_files"] = nlohmann::ordered_json::array();
  for (const auto& d : r.dot_files)
    dots.push_back(d.string());
  return j.dump(2) + "\n";
}

}  // namespace pabt::executive
