#include "executive/batch/result_line.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace pabt::batch {
namespace {

// What `pabt run --report` writes (executive::to_json), trimmed to what the line reads, plus
// a field the line does not know.
const char* kReport = R"json({
  "scenario": "slip", "file": "/abs/scenarios/slip.yaml", "seed": 3, "executive": "pabt",
  "full_plans": 0, "outcome": "goal_reached", "sim_time": 17.5, "wall_seconds": 0.4,
  "ticks": 176, "expansions": 4, "conflicts": 1, "planning_cpu_seconds": 0.012,
  "motion": {"base_plans": 2, "arm_plans": 3, "failed_plans": 0, "ik_queries": 9,
             "cpu_seconds": 0.01, "planning_collision_checks": 1750, "planning_ik_solves": 7,
             "timed_out_plans": 1},
  "halts": 12, "tree_nodes": 40, "something_new": [1, 2],
  "world_events": [
    {"t": 6.0, "type": "fault", "name": "cube_slips", "kind": "Slip", "description": "..."},
    {"t": 9.0, "type": "event", "name": "late", "kind": "TeleportObject", "description": "..."}
  ],
  "refinements": [
    {"t": 0.0, "cpu_seconds": 0.001, "kind": "expanded", "condition": "in_region(cube, zone)"
},
    {"t": 3.1, "cpu_seconds": 0.002, "kind": "expanded", "condition": "reachable(arm, zone#1)"},
    {"t": 6.0, "cpu_seconds": 0.001, "kind": "expanded", "condition": "holding(arm, cube)"},
    {"t": 6.6, "cpu_seconds": 0.003, "kind": "resampled", "action": "PickSide(arm, cube)"}
  ],
  "planning_cpu_steps": [
    {"t": 0.0, "planner_seconds": 0.001, "action_motion_seconds": 0.003,
     "planner_collision_checks": 400, "planner_ik_solves": 4, "action_collision_checks": 600},
    {"t": 3.1, "planner_seconds": 0.002, "action_motion_seconds": 0.0,
     "planner_collision_checks": 400, "planner_ik_solves": 1},
    {"t": 6.0, "planner_seconds": 0.001, "action_motion_seconds": 0.0005,
     "planner_collision_checks": 100, "planner_ik_solves": 2, "action_collision_checks": 200},
    {"t": 6.6, "planner_seconds": 0.003, "action_motion_seconds": 0.0015,
     "planner_collision_checks": 50, "action_collision_checks": 0, "action_ik_solves": 1}
  ]
})json";

// The baseline's report: plan searches instead of refinements.
const char* kReplanReport = R"json({
  "scenario": "slip", "executive": "replan", "full_plans": 2, "outcome": "goal_reached",
  "sim_time": 27.0, "expansions": 9, "planning_cpu_seconds": 0.03,
  "world_events": [{"t": 5.5, "type": "fault", "name": "cube_slips"}],
  "refinements": [],
  "plans": [
    {"t": 0.0, "reason": "start", "found": true, "expansions": 5, "cpu_seconds": 0.01},
    {"t": 6.2, "reason": "step 2 failed: Pick(arm, cube)", "found": true, "expansions": 4,
     "cpu_seconds": 0.02}
  ],
  "planning_cpu_steps": [{"t": 0.0, "planner_seconds": 0.01, "action_motion_seconds": 0.0},
                         {"t": 6.2, "planner_seconds": 0.02, "action_motion_seconds": 0.001}]
})json";

Job job() {
  return Job{7, "scenarios/slip.yaml", 3, "pabt"};
}

TEST(ResultLine, FromAReport) {
  const ResultLine l = result_from_report(job(), kReport, "goal_reached");
  EXPECT_EQ(l.job, 7u);
  EXPECT_EQ(l.scenario, "slip");
  EXPECT_EQ(l.file, "scenarios/slip.yaml");  // as the batch was given it, not the absolute path
  EXPECT_EQ(l.outcome, "goal_reached");
  EXPECT_TRUE(l.success);
  EXPECT_TRUE(l.error.empty());
  EXPECT_DOUBLE_EQ(l.sim_time, 17.5);
  EXPECT_EQ(l.ticks, 176u);
  EXPECT_EQ(l.expansions, 4u);
  EXPECT_EQ(l.planner_calls, 4u);
  EXPECT_EQ(l.motion_plans, 5u);
  EXPECT_EQ(l.halts, 12u);
  EXPECT_EQ(l.tree_nodes, 40u);
  EXPECT_EQ(l.conflicts, 1u);
  ASSERT_EQ(l.disturbances.size(), 2u);
  // A refinement at the very time of the disturbance counts as after it (as the expect:
  // fact no_expansion_after does).
  EXPECT_EQ(l.disturbances[0].name, "cube_slips");
  EXPECT_EQ(l.disturbances[0].type, "fault");
  EXPECT_EQ(l.disturbances[0].planner_calls_after, 2u);
  EXPECT_EQ(l.disturbances[0].expansions_after, 1u);
  EXPECT_EQ(l.disturbances[0].expanded_after, std::vector<std::string>{"holding(arm, cube)"});
  EXPECT_DOUBLE_EQ(l.disturbances[0].planner_cpu_after, 0.004);
  EXPECT_DOUBLE_EQ(l.disturbances[0].planning_cpu_after, 0.006);
  EXPECT_EQ(l.planning_collision_checks, 1750u);
  EXPECT_EQ(l.planning_ik_solves, 7u);
  EXPECT_EQ(l.motion_timeouts, 1u);
  EXPECT_EQ(l.planner_collision_checks, 950u);
  EXPECT_EQ(l.planner_ik_solves, 7u);
  // From the fault on: the planner's checks 100 + 50, the actions' 200 more; IK 2, and 1 more.
  EXPECT_EQ(l.disturbances[0].planner_checks_after, 150u);
  EXPECT_EQ(l.disturbances[0].planning_checks_after, 350u);
  EXPECT_EQ(l.disturbances[0].planner_ik_solves_after, 2u);
  EXPECT_EQ(l.disturbances[0].planning_ik_solves_after, 3u);
  EXPECT_EQ(l.disturbances[1].planner_calls_after, 0u);
  EXPECT_DOUBLE_EQ(l.disturbances[1].planning_cpu_after, 0.0);
  EXPECT_EQ(l.disturbances[1].planning_checks_after, 0u);
  EXPECT_EQ(l.first_disturbance()->name, "cube_slips");
  EXPECT_EQ(l.last_disturbance()->name, "late");
}

TEST(ResultLine, TheBaselinesPlanSearchesAreItsPlannerCalls) {
  const ResultLine l =
      result_from_report(Job{8, "scenarios/slip.yaml", 3, "replan"}, kReplanReport, "goal_reached");
  EXPECT_EQ(l.full_plans, 2u);
  EXPECT_EQ(l.planner_calls, 2u);
  EXPECT_DOUBLE_EQ(l.planner_cpu_seconds, 0.03);
  ASSERT_EQ(l.disturbances.size(), 1u);
  const Disturbance& d = l.disturbances[0];
  EXPECT_EQ(d.planner_calls_after, 1u);
  EXPECT_EQ(d.expansions_after, 4u);
  EXPECT_EQ(d.expanded_after, std::vector<std::string>{"plan 2: step 2 failed: Pick(arm, cube)"});
  EXPECT_DOUBLE_EQ(d.planner_cpu_after, 0.02);
  EXPECT_DOUBLE_EQ(d.planning_cpu_after, 0.021);
  // ... and they survive the trip through a result line.
  const ResultLine back = parse_result_line(to_json_line(l));
  EXPECT_EQ(back.disturbances[0].expanded_after, d.expanded_after);
  EXPECT_DOUBLE_EQ(back.disturbances[0].planner_cpu_after, 0.02);
  EXPECT_DOUBLE_EQ(back.disturbances[0].planning_cpu_after, 0.021);
}

TEST(ResultLine, SuccessIsTheExpectedOutcome) {
  EXPECT_FALSE(result_from_report(job(), kReport, "unachievable").success);
  EXPECT_FALSE(result_from_report(job(), kReport, "").success);
}

TEST(ResultLine, AReportWithoutTheLogsCountsZero) {
  const ResultLine l = result_from_report(
      job(), R"({"scenario": "x", "outcome": "time_limit", "sim_time": 90})", "goal_reached");
  EXPECT_EQ(l.outcome, "time_limit");
  EXPECT_FALSE(l.success);
  EXPECT_EQ(l.planner_calls, 0u);
  EXPECT_TRUE(l.disturbances.empty());
  EXPECT_THROW(result_from_report(job(), "not json", "goal_reached"), std::runtime_error);
  EXPECT_THROW(result_from_report(job(), "[1, 2]", "goal_reached"), std::runtime_error);
}

TEST(ResultLine, RoundTripsThroughJson) {
  const ResultLine a = result_from_report(job(), kReport, "goal_reached");
  const std::string text = to_json_line(a);
  EXPECT_EQ(text.find('\n'), std::string::npos);
  const ResultLine b = parse_result_line(text);
  EXPECT_EQ(to_json_line(b), text);
  EXPECT_NE(text.find(R"("expansions_after_first_disturbance":1)"), std::string::npos) << text;
  EXPECT_NE(text.find(R"("planner_calls_after_last_disturbance":0)"), std::string::npos);
  EXPECT_NE(text.find(R"("planning_collision_checks":1750)"), std::string::npos);
  EXPECT_NE(text.find(R"("motion_timeouts":1)"), std::string::npos);
  EXPECT_NE(text.find(R"("planner_checks_after_first_disturbance":150)"), std::string::npos);
  EXPECT_NE(text.find(R"("planning_checks_after_first_disturbance":350)"), std::string::npos);
  EXPECT_NE(text.find(R"("planner_ik_solves_after_first_disturbance":2)"), std::string::npos);
  EXPECT_NE(text.find(R"("error":null)"), std::string::npos);
}

TEST(ResultLine, AnUndisturbedTwinIsMarkedAndOlderLinesAreNot) {
  Job twin = job();
  twin.undisturbed = true;
  const ResultLine a = result_from_report(twin, kReport, "goal_reached");
  EXPECT_TRUE(a.undisturbed);
  const std::string text = to_json_line(a);
  EXPECT_NE(text.find(R"("undisturbed":true)"), std::string::npos) << text;
  EXPECT_TRUE(parse_result_line(text).undisturbed);
  EXPECT_TRUE(result_from_error(twin, "slip", "goal_reached", "boom", 0.0).undisturbed);
  EXPECT_NE(to_json_line(result_from_report(job(), kReport, "goal_reached"))
                .find(R"("undisturbed":false)"),
            std::string::npos);
  // A line written before the field existed is a disturbed run.
  EXPECT_FALSE(
      parse_result_line(
          R"({"job":0,"scenario":"s","seed":1,"executive":"pabt","outcome":"goal_reached"})")
          .undisturbed);
}

TEST(ResultLine, AnErrorLineHasNoMetrics) {
  const ResultLine e =
      result_from_error(job(), "slip", "goal_reached", "exit code 2: pabt: error: boom", 0.25);
  EXPECT_EQ(e.outcome, "error");
  EXPECT_FALSE(e.success);
  const std::string text = to_json_line(e);
  for (const char* field :
       {R"("sim_time":null)", R"("expansions":null)", R"("planning_cpu_seconds":null)",
        R"("tree_nodes":null)", R"("expansions_after_first_disturbance":null)"}) {
    EXPECT_NE(text.find(field), std::string::npos) << field << " in " << text;
  }
  EXPECT_NE(text.find(R"("error":"exit code 2: pabt: error: boom")"), std::string::npos);
  const ResultLine back = parse_result_line(text);
  EXPECT_FALSE(back.has_report);
  EXPECT_EQ(back.error, e.error);
  EXPECT_DOUBLE_EQ(back.wall_seconds, 0.25);
  // An error needs a message even when the child gave none.
  EXPECT_FALSE(result_from_error(job(), "slip", "", "", 0).error.empty());
}

TEST(ResultLine, TheFailureClassRoundTripsAndAGoalReachedHasNone) {
  // A run that missed its goal: its report's class is carried to the line and back.
  std::string livelock = kReport;
  livelock.replace(livelock.find(R"("outcome": "goal_reached")"),
                   std::string(R"("outcome": "goal_reached")").size(),
                   R"("outcome": "livelock", "failure_class": "livelock")");
  const ResultLine a = result_from_report(job(), livelock, "goal_reached");
  EXPECT_EQ(a.outcome, "livelock");
  EXPECT_EQ(a.failure_class, "livelock");
  const std::string text = to_json_line(a);
  EXPECT_NE(text.find(R"("failure_class":"livelock")"), std::string::npos) << text;
  const ResultLine b = parse_result_line(text);
  EXPECT_EQ(b.failure_class, "livelock");
  EXPECT_EQ(to_json_line(b), text);

  const ResultLine reached = result_from_report(job(), kReport, "goal_reached");
  EXPECT_TRUE(reached.failure_class.empty());
  EXPECT_NE(to_json_line(reached).find(R"("failure_class":null)"), std::string::npos);
  EXPECT_TRUE(parse_result_line(to_json_line(reached)).failure_class.empty());

  // A run without a report: a crash unless the caller says otherwise.
  EXPECT_EQ(result_from_error(job(), "slip", "goal_reached", "signal 11", 1.0).failure_class,
            "crash");
  const ResultLine timeout =
      result_from_error(job(), "slip", "goal_reached", "timed out", 1.0, "timeout");
  EXPECT_EQ(parse_result_line(to_json_line(timeout)).failure_class, "timeout");
}

TEST(ResultLine, RejectsWhatIsNoResult) {
  EXPECT_THROW(parse_result_line("{}"), std::runtime_error);
  EXPECT_THROW(parse_result_line("{\"job\": 1}"), std::runtime_error);
  EXPECT_THROW(parse_result_line("garbage"), std::runtime_error);
  EXPECT_THROW(parse_result_line(R"({"job": "one", "scenario": "s", "seed": 1,
                                     "executive": "pabt", "outcome": "goal_reached"})"),
               std::runtime_error);
}

TEST(ResultLine, TimingFieldsAreTheMeasuredOnes) {
  const auto& f = timing_fields();
  EXPECT_NE(std::find(f.begin(), f.end(), "wall_seconds"), f.end());
  EXPECT_NE(std::find(f.begin(), f.end(), "planning_cpu_seconds"), f.end());
  EXPECT_EQ(std::find(f.begin(), f.end(), "sim_time"), f.end());
  // The work counts repeat exactly: a re-run of a seed must match them.
  EXPECT_EQ(std::find(f.begin(), f.end(), "planning_collision_checks"), f.end());
  EXPECT_EQ(std::find(f.begin(), f.end(), "planner_checks_after_first_disturbance"), f.end());
}

}  // namespace
}  // namespace pabt::batch
