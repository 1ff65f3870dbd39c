// docs/trace.schema.json against real traces: every line of runs that exercise every line
// type validates, and a renamed, dropped or extra field does not.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "executive/executive.hpp"
#include "json_schema_check.hpp"
#include "run_test_scenarios.hpp"
#include "scenario_test_support.hpp"

namespace pabt::executive {
namespace {

using Json = nlohmann::json;

Json trace_schema() {
  return Json::parse(testing::read_text(std::string(PABT_SOURCE_DIR) + "/docs/trace.schema.json"));
}

// Every line of a run's trace, checked; returns the line types seen.
std::set<std::string> check_trace(const Scenario& s, RunOptions o, const std::string& name) {
  testing::TempDir dir("trace_schema_" + name);
  o.trace_file = dir.path() / "trace.jsonl";
  Executive(s, o).run();
  const Json schema = trace_schema();
  std::istringstream in(testing::read_text(o.trace_file));
  std::set<std::string> types;
  std::size_t n = 0;
  for (std::string l; std::getline(in, l);) {
    ++n;
    const Json j = Json::parse(l);
    types.insert(j.at("type").get<std::string>());
    EXPECT_EQ(pabt::testing::schema_error(schema, j, schema), "")
        << name << " line " << n << ": " << l.substr(0, 200);
  }
  return types;
}

TEST(TraceSchema, RealTracesValidate) {
  std::set<std::string> seen = check_trace(testing::pick_and_place(), {}, "pick_and_place");
  for (const char* name :
       {"moving_obstacle", "blocking_cube", "arm_failure", "grasp_failure", "unachievable"}) {
    for (const auto& t : check_trace(testing::shipped(name), {}, name))
      seen.insert(t);
  }
  RunOptions replan;
  replan.executive = ExecutiveKind::Replan;
  for (const auto& t : check_trace(testing::pick_and_place(), replan, "replan"))
    seen.insert(t);
  EXPECT_THAT(
      seen, ::testing::IsSupersetOf({"start", "scene", "poses", "tree", "route", "tick", "halt",
                                     "action_start", "action_end", "expansion", "conflict", "event",
                                     "fault", "unachievable", "plan", "end"}));
}

TEST(TraceSchema, ARenamedDroppedOrExtraFieldFails) {
  const Json schema = trace_schema();
  const Json end =
      Json::parse(R"({"type":"end","t":1.5,"outcome":"goal_reached","ticks":15,"expansions":4})");
  EXPECT_EQ(pabt::testing::schema_error(schema, end, schema), "");
  Json renamed = end;
  renamed.erase("ticks");
  renamed["tick_count"] = 15;
  EXPECT_NE(pabt::testing::schema_error(schema, renamed, schema), "");
  Json dropped = end;
  dropped.erase("outcome");
  EXPECT_THAT(pabt::testing::schema_error(schema, dropped, schema),
              ::testing::HasSubstr("missing outcome"));
  Json wrong = end;
  wrong["outcome"] = "reached";
  EXPECT_NE(pabt::testing::schema_error(schema, wrong, schema), "");
  Json unknown = Json::parse(R"({"type":"teleport","t":0})");
  EXPECT_NE(pabt::testing::schema_error(schema, unknown, schema), "");
}

}  // namespace
}  // namespace pabt::executive
