#include "executive/batch/summary.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "executive/batch/summary_plots.hpp"
#include "executive/batch/svg_plot.hpp"
#include "xml_check.hpp"

namespace pabt::batch {
namespace {

namespace fs = std::filesystem;

// Hand-written result lines: alpha has 5 PA-BT runs (one ran out of time) and 2 baseline
// runs (one threw); beta has PA-BT only, one run being the expected "unachievable".
const char*
    kLines
        [] =
            {
                R"({"job":0,"scenario":"alpha","file":"a.yaml","seed":1,"executive":"pabt","outcome":"goal_reached","expected_outcome":"goal_reached","success":true,"error":null,"sim_time":10,"wall_seconds":0.1,"expansions":4,"full_plans":0,"planning_cpu_seconds":0.001,"planning_collision_checks":100,"disturbances":[{"name":"ball_in","type":"event","t":2,"planner_calls_after":2,"expansions_after":2,"planner_checks_after":50,"planner_ik_solves_after":2},{"name":"ball_out","type":"event","t":5,"planner_calls_after":0,"expansions_after":0}]})",
                R"({"job":1,"scenario":"alpha","file":"a.yaml","seed":1,"executive":"replan","outcome":"goal_reached","expected_outcome":"goal_reached","success":true,"error":null,"sim_time":50,"wall_seconds":0.5,"expansions":0,"full_plans":3,"planning_cpu_seconds":0.02,"planning_collision_checks":3000,"disturbances":[{"name":"ball_out","type":"event","t":6,"planner_calls_after":1,"expansions_after":0,"planner_checks_after":2000,"planner_ik_solves_after":12}]})",
                R"({"job":2,"scenario":"alpha","file":"a.yaml","seed":2,"executive":"pabt","outcome":"goal_reached","expected_outcome":"goal_reached","success":true,"error":null,"sim_time":20,"wall_seconds":0.2,"expansions":6,"full_plans":0,"planning_cpu_seconds":0.002,"planning_collision_checks":200,"disturbances":[{"name":"ball_in","type":"event","t":2,"planner_calls_after":2,"expansions_after":2,"planner_checks_after":150,"planner_ik_solves_after":4},{"name":"ball_out","type":"event","t":5,"planner_calls_after":1,"expansions_after":0}]})",
                R"({"job":3,"scenario":"alpha","file":"a.yaml","seed":2,"executive":"replan","outcome":"error","expected_outcome":"goal_reached","success":false,"error":"exit code 2: pabt: error: boom","sim_time":null,"wall_seconds":0.05,"expansions":null,"full_plans":null,"planning_cpu_seconds":null,"disturbances":[]})",
                R"({"job":4,"scenario":"alpha","file":"a.yaml","seed":3,"executive":"pabt","outcome":"goal_reached","expected_outcome":"goal_reached","success":true,"error":null,"sim_time":30,"wall_seconds":0.3,"expansions":8,"full_plans":0,"planning_cpu_seconds":0.003,"planning_collision_checks":300,"disturbances":[]})",
                R"({"job":6,"scenario":"alpha","file":"a.yaml","seed":4,"executive":"pabt","outcome":"goal_reached","expected_outcome":"goal_reached","success":true,"error":null,"sim_time":40,"wall_seconds":0.4,"expansions":10,"full_plans":0,"planning_cpu_seconds":0.004,"planning_collision_checks":400,"disturbances":[]})",
                R"({"job":8,"scenario":"alpha","file":"a.yaml","seed":5,"executive":"pabt","outcome":"time_limit","expected_outcome":"goal_reached","success":false,"error":null,"sim_time":1000,"wall_seconds":9.0,"expansions":12,"full_plans":0,"planning_cpu_seconds":0.1,"planning_collision_checks":1000,"motion_timeouts":2,"disturbances":[]})",
                R"({"job":10,"scenario":"beta","file":"b.yaml","seed":1,"executive":"pabt","outcome":"unachievable","expected_outcome":"unachievable","success":true,"error":null,"sim_time":0,"wall_seconds":0.01,"expansions":0,"full_plans":0,"planning_cpu_seconds":0.0001,"disturbances":[]})",
};

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("pabt_summary_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<ResultLine> lines_from(std::vector<std::string> texts, const std::string& name) {
  const fs::path file = scratch(name) / "results.jsonl";
  std::ofstream out(file);
  for (const std::string& t : texts)
    out << t << "\n\n";  // blank lines are allowed
  out.close();
  return read_result_files({file.string()});
}

std::vector<std::string> all_lines() {
  return {std::begin(kLines), std::end(kLines)};
}

std::string printed(const Summary& s, bool markdown = false) {
  std::ostringstream o;
  print_summary(s, o, markdown);
  return o.str();
}

TEST(Summary, StatisticsPerScenarioAndExecutive) {
  const Summary s = summarize(lines_from(all_lines(), "stats"));
  EXPECT_EQ(s.lines, 8u);
  ASSERT_EQ(s.groups.size(), 3u);
  const GroupSummary* p = s.find("alpha", "pabt");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->runs, 5u);
  EXPECT_EQ(p->successes, 4u);
  EXPECT_DOUBLE_EQ(p->success_rate(), 0.8);
  // Time to goal over the successful runs only: 10, 20, 30, 40.
  EXPECT_DOUBLE_EQ(*p->time_median, 25);
  EXPECT_DOUBLE_EQ(*p->time_p95, 40);
  // Effort over every run with a report: CPU 1, 2, 3, 4, 100 ms.
  EXPECT_DOUBLE_EQ(*p->cpu_median, 0.003);
  EXPECT_DOUBLE_EQ(*p->cpu_p95, 0.1);
  EXPECT_DOUBLE_EQ(*p->expansions_median, 8);
  EXPECT_DOUBLE_EQ(*p->full_plans_median, 0);
  EXPECT_DOUBLE_EQ(*p->wall_median, 0.3);

  const GroupSummary* r = s.find("alpha", "replan");
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->runs, 2u);
  EXPECT_EQ(r->errors, 1u);
  EXPECT_DOUBLE_EQ(r->success_rate(), 0.5);
  EXPECT_DOUBLE_EQ(*r->time_median, 50);
  EXPECT_DOUBLE_EQ(*r->full_plans_median, 3);
  EXPECT_DOUBLE_EQ(*p->collision_checks_median, 300);
  EXPECT_DOUBLE_EQ(*p->planner_checks_after_first_disturbance_median, 100);
  EXPECT_DOUBLE_EQ(*p->planner_ik_after_first_disturbance_median, 3);
  EXPECT_DOUBLE_EQ(*r->planner_checks_after_first_disturbance_median, 2000);

  const GroupSummary* b = s.find("beta", "pabt");
  ASSERT_NE(b, nullptr);
  EXPECT_DOUBLE_EQ(b->success_rate(), 1.0);  // unachievable was expected
  EXPECT_EQ(s.find("beta", "replan"), nullptr);
}

TEST(Summary, PlanningAfterEachDisturbance) {
  const Summary s = summarize(lines_from(all_lines(), "disturbances"));
  const GroupSummary* p = s.find("alpha", "pabt");
  ASSERT_EQ(p->disturbances.size(), 2u);
  const DisturbanceSummary& in = p->disturbances[0];  // by median time: ball_in first
  const DisturbanceSummary& out = p->disturbances[1];
  EXPECT_EQ(in.name, "ball_in");
  EXPECT_EQ(in.fired, 2u);
  EXPECT_EQ(in.no_expansion_after, 0u);
  EXPECT_DOUBLE_EQ(*in.expansions_after_median, 2);
  EXPECT_EQ(out.name, "ball_out");
  EXPECT_EQ(out.fired, 2u);
  EXPECT_EQ(out.no_expansion_after, 2u);
  EXPECT_EQ(out.no_planner_call_after, 1u);  // seed 2 re-sampled once
  EXPECT_DOUBLE_EQ(out.planner_calls_after_max, 1);
}

TEST(Summary, TheTableAndTheComparison) {
  const std::string text = printed(summarize(lines_from(all_lines(), "table")));
  EXPECT_NE(text.find("time med (s)"), std::string::npos) << text;
  EXPECT_NE(text.find("80 %"), std::string::npos) << text;
  EXPECT_NE(text.find("25.0"), std::string::npos);   // median time to goal
  EXPECT_NE(text.find("100.0"), std::string::npos);  // CPU p95 in ms
  EXPECT_NE(text.find("ball_out (event)"), std::string::npos);
  EXPECT_NE(text.find("pabt ≥ replan"), std::string::npos);
  // alpha: PA-BT 80 % against the baseline's 50 %; CPU medians 3 ms against 20 ms.
  EXPECT_NE(text.find("0.15×"), std::string::npos) << text;
  // ... collision checks 300 against 3000; from the first disturbance on, the planner's 100 checks
  // and 3 IK solves (medians of 50 and 150, 2 and 4) against 2000 and 12.
  EXPECT_NE(text.find("0.10×"), std::string::npos) << text;
  EXPECT_NE(text.find("0.05×"), std::string::npos) << text;
  EXPECT_NE(text.find("0.25×"), std::string::npos) << text;
  EXPECT_NE(text.find("(1 of 8 runs here"), std::string::npos) << text;
  const std::string md = printed(summarize(lines_from(all_lines(), "markdown")), true);
  EXPECT_NE(md.find("| scenario | executive | runs |"), std::string::npos) << md;
  EXPECT_NE(md.find("| alpha | pabt | 5 | 80 % |"), std::string::npos) << md;
}

// Undisturbed twins (pabt batch --without-disturbances) pair with the disturbed runs of the same
// file, seed and executive: alpha's PA-BT seeds 1 and 2 (disturbed: planner checks 80 and 200,
// IK 5 and 9) and the baseline's seed 1 (3000 checks); seed 3 had no disturbance and does not
// count; the twin of a run nobody made is left alone.
std::vector<std::string> lines_with_twins() {
  std::vector<std::string> out = all_lines();
  const auto set = [](std::string line, const std::string& key, const std::string& value) {
    const std::string field = "\"" + key + "\":";
    const auto at = line.find(field);
    if (at == std::string::npos) {
      line.insert(1, field + value + ",");
    } else {
      const auto end = line.find_first_of(",}", at);
      line.replace(at + field.size(), end - at - field.size(), value);
    }
    return line;
  };
  out[0] = set(set(set(out[0], "planner_collision_checks", "80"), "planner_ik_solves", "5"),
               "planner_cpu_seconds", "0.008");
  out[2] = set(set(set(out[2], "planner_collision_checks", "200"), "planner_ik_solves", "9"),
               "planner_cpu_seconds", "0.010");
  out[1] = set(set(set(out[1], "planner_collision_checks", "3000"), "planner_ik_solves", "40"),
               "planner_cpu_seconds", "0.030");
  const std::string twin =
      R"("undisturbed":true,"outcome":"goal_reached","expected_outcome":"goal_reached","success":true,"error":null,"sim_time":9,"wall_seconds":0.1,"disturbances":[],)";
  const auto twin_line = [&](int job, int seed, const char* executive, int checks, int ik,
                             const char* cpu) {
    return "{\"job\":" + std::to_string(job) + R"(,"scenario":"alpha","file":"a.yaml","seed":)" +
           std::to_string(seed) + R"(,"executive":")" + executive + "\"," + twin +
           "\"planner_collision_checks\":" + std::to_string(checks) +
           ",\"planner_ik_solves\":" + std::to_string(ik) + ",\"planner_cpu_seconds\":" + cpu + "}";
  };
  out.push_back(twin_line(0, 1, "pabt", 60, 5, "0.006"));       // + 20 checks, + 0 IK, + 2 ms
  out.push_back(twin_line(2, 2, "pabt", 240, 3, "0.004"));      // - 40 checks, + 6 IK, + 6 ms
  out.push_back(twin_line(1, 1, "replan", 2000, 10, "0.010"));  // + 1000, + 30, + 20 ms
  out.push_back(twin_line(4, 3, "pabt", 300, 0, "0.003"));      // seed 3: nothing fired
  out.push_back(twin_line(20, 9, "pabt", 1, 1, "0.001"));       // no disturbed run
  return out;
}

TEST(Summary, UndisturbedTwinsGiveWhatTheDisturbancesCost) {
  const Summary s = summarize(lines_from(lines_with_twins(), "twins"));
  EXPECT_EQ(s.lines, 13u);
  EXPECT_EQ(s.undisturbed_lines, 5u);
  EXPECT_EQ(s.duplicates, 0u) << "a twin is not a repeat of its run";
  const GroupSummary* p = s.find("alpha", "pabt");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->runs, 5u) << "twins stay out of the groups";
  ASSERT_EQ(p->extra_planner_checks.size(), 2u);
  EXPECT_DOUBLE_EQ(*p->extra_planner_checks_median, -10);  // of +20 and -40
  EXPECT_DOUBLE_EQ(*p->extra_planner_ik_median, 3);
  EXPECT_NEAR(*p->extra_planner_cpu_median, 0.004, 1e-12);
  const GroupSummary* r = s.find("alpha", "replan");
  ASSERT_EQ(r->extra_planner_checks.size(), 1u);
  EXPECT_DOUBLE_EQ(*r->extra_planner_checks_median, 1000);
  const std::string text = printed(s, true);
  EXPECT_NE(text.find("| extra planner checks med pabt | replan | pabt / replan |"),
            std::string::npos)
      << text;
  // Checks -10 against 1000, IK solves 3 against 30, CPU 4 ms against 20 ms.
  EXPECT_NE(
      text.find("| alpha | 2 / 1 | -10 | 1000 | -0.01× | 3 | 30 | 0.10× | 4.0 | 20.0 | 0.20× |"),
      std::string::npos)
      << text;
  EXPECT_NE(text.find("8 runs (and 5 undisturbed twins)"), std::string::npos) << text;
  // Without twins there is no such table.
  EXPECT_EQ(printed(summarize(lines_from(all_lines(), "no_twins"))).find("extra planner"),
            std::string::npos);
}

TEST(Summary, TheOrderOfTheLinesDoesNotMatter) {
  // Concatenated shards arrive in any order.
  auto shuffled = all_lines();
  std::mt19937 rng(3);
  std::shuffle(shuffled.begin(), shuffled.end(), rng);
  ASSERT_NE(shuffled, all_lines());
  EXPECT_EQ(printed(summarize(lines_from(shuffled, "shuffled"))),
            printed(summarize(lines_from(all_lines(), "ordered"))));
}

TEST(Summary, RepeatedJobsAreReported) {
  auto twice = all_lines();
  twice.push_back(kLines[0]);
  const std::string text = printed(summarize(lines_from(twice, "twice")));
  EXPECT_NE(text.find("warning: 1 lines repeat"), std::string::npos) << text;
}

TEST(Summary, ABadLineNamesItsFileAndLine) {
  const fs::path file = scratch("bad") / "bad.jsonl";
  std::ofstream(file) << kLines[0] << "\n{\"job\": 1}\n";
  try {
    read_result_files({file.string()});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.jsonl:2: not a batch result"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(read_result_files({(scratch("none") / "missing.jsonl").string()}),
               std::runtime_error);
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(SummaryPlots, WellFormedSvgWithTheExpectedSeries) {
  const fs::path dir = scratch("plots") / "svg";  // created by the writer
  const auto files = write_summary_plots(summarize(lines_from(all_lines(), "plots")), dir);
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0].filename(), "time_to_goal.svg");
  EXPECT_EQ(files[1].filename(), "planning_cpu.svg");
  const std::string time = read(files[0]);
  const std::string cpu = read(files[1]);
  for (const std::string* svg : {&time, &cpu}) {
    const auto problem = pabt::test::xml_problem(*svg);
    EXPECT_FALSE(problem.has_value()) << *problem;
    EXPECT_NE(svg->find("<svg xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
    EXPECT_NE(svg->find("class=\"legend\""), std::string::npos);
  }
  // Time to goal: alpha's four successful PA-BT runs (median 25) and its one successful
  // baseline run; beta's baseline slot says it did not run.
  EXPECT_NE(time.find(R"(data-panel="alpha" data-label="pabt" data-count="4" data-median="25")"),
            std::string::npos)
      << time;
  EXPECT_NE(time.find(R"(data-panel="alpha" data-label="replan" data-count="1")"),
            std::string::npos);
  EXPECT_NE(time.find(R"(data-panel="beta" data-label="replan" data-count="0")"),
            std::string::npos);
  EXPECT_NE(time.find(">not run<"), std::string::npos);
  EXPECT_NE(time.find("time to goal (s)"), std::string::npos);
  EXPECT_NE(time.find("Simulated time to goal"), std::string::npos);
  EXPECT_EQ(std::count(time.begin(), time.end(), '\n') > 10, true);
  // CPU in ms, over every run with a report: alpha PA-BT has 5 (median 3 ms).
  EXPECT_NE(cpu.find(R"(data-panel="alpha" data-label="pabt" data-count="5" data-median="3")"),
            std::string::npos)
      << cpu;
  EXPECT_NE(cpu.find("planning CPU (ms)"), std::string::npos);
  // One dot per run drawn.
  std::size_t dots = 0;
  for (std::size_t at = cpu.find("class=\"run\""); at != std::string::npos;
       at = cpu.find("class=\"run\"", at + 1))
    ++dots;
  EXPECT_EQ(dots, 5u + 1u + 1u);  // alpha pabt, alpha replan, beta pabt
}

TEST(SvgPlot, EscapesNamesAndDrawsEmptySeries) {
  const std::string svg =
      distribution_svg({{"a<b&c", {{"pabt", "#1f77b4", {}, "no runs"}}}}, {"T \"x\"", "s", "y"});
  EXPECT_FALSE(pabt::test::xml_problem(svg).has_value()) << svg;
  EXPECT_NE(svg.find("a&lt;b&amp;c"), std::string::npos);
  EXPECT_NE(svg.find(">no runs<"), std::string::npos);
}

}  // namespace
}  // namespace pabt::batch
