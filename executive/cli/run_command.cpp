#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "executive/cli/commands.hpp"
#include "executive/cli/flag_checks.hpp"
#include "executive/executive.hpp"
#include "executive/value_ranges.hpp"

namespace pabt::cli {

namespace {

struct RunArgs {
  std::string file;
  std::vector<std::string> plugins;
  std::optional<std::uint64_t> seed;
  std::string dot_dir, trace, report, html;
  std::optional<double> max_sim_time;
  double trace_poses_hz = 5.0;
  bool svg = false;
  bool quiet = false;
  bool without_disturbances = false;
  bool fold_finished = true;
  std::string executive = "pabt";
  std::string heuristic = "add";
  double weight = 1.0;
};

int run(const RunArgs& a) {
  load_domain_plugins(a.plugins);
  executive::Scenario scenario = load(a.file, a.seed);
  if (a.without_disturbances) executive::remove_disturbances(scenario);
  executive::RunOptions options;
  options.domain = &binding_for(scenario);
  options.executive =
      a.executive == "replan" ? executive::ExecutiveKind::Replan : executive::ExecutiveKind::Pabt;
  options.replan.heuristic = a.heuristic == "max"     ? planner::SearchHeuristic::Max
                             : a.heuristic == "blind" ? planner::SearchHeuristic::Blind
                                                      : planner::SearchHeuristic::Add;
  options.replan.weight = a.weight;
  options.max_sim_time = a.max_sim_time;
  options.dot_dir = a.dot_dir;
  options.svg = a.svg;
  options.trace_file = a.trace;
  // The page is written from the trace: without --trace, from a temporary one.
  std::optional<executive::replay::ThreeJs> three;
  std::filesystem::path page_trace = a.trace;
  if (!a.html.empty()) {
    three = executive::replay::load_three();  // before the run: a missing package fails fast
    if (page_trace.empty()) page_trace = a.html + ".trace.jsonl";
    options.trace_file = page_trace;
  }
  options.trace_poses_hz = a.trace_poses_hz;
  const bool live = !a.quiet && isatty(STDERR_FILENO) != 0;
  if (live) {
    options.on_progress = [](const executive::Progress& p) {
      if (p.ticks % 10 != 0) return;
      std::fprintf(stderr,
                   "\r  t %6.1f / %.0f s   ticks %6llu   expansions %3zu   tree %4zu nodes ",
                   p.sim_time, p.max_sim_time, static_cast<unsigned long long>(p.ticks),
                   p.expansions, p.tree_nodes);
    };
  }
  if (!a.quiet) std::cout << "running " << scenario.name << " (" << scenario.file.string() << ")\n";
  std::ofstream report_file;  // opened now, so that a bad path fails before the run
  if (!a.report.empty()) report_file = open_output(a.report, "report");
  executive::Executive exec(scenario, options);
  const executive::RunReport report = exec.run();
  if (live) std::fprintf(stderr, "\r%80s\r", "");
  print_summary(report, std::cout);
  if (!a.dot_dir.empty()) {
    std::cout << "  DOT snapshots (" << report.dot_files.size() << ") in " << a.dot_dir
              << "/, the refined tree is " << report.dot_files.back().string() << "\n";
  }
  if (!a.trace.empty()) std::cout << "  trace: " << a.trace << "\n";
  if (report_file.is_open()) {
    report_file << executive::to_json(report);
    if (!report_file.flush()) throw std::runtime_error(a.report + ": cannot write the report");
    std::cout << "  report: " << a.report << "\n";
  }
  if (three) {
    executive::replay::PageOptions page;
    page.fold_finished = a.fold_finished;
    std::string note;
    page.visuals = executive::replay::load_page_visuals(scenario.world.robot, note);
    if (!page.visuals) std::cerr << "pabt run: the page draws no visuals: " << note << "\n";
    print_page_written(
        a.html, executive::replay::write_replay_page(page_trace, a.html, *three, page), std::cout);
    if (a.trace.empty()) std::filesystem::remove(page_trace);
  }
  return report.outcome == executive::Outcome::GoalReached ? kExitOk : kExitNotReached;
}

}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Run a scenario headless and print a summary");
  cmd->add_option("FILE", args->file, "Scenario file (YAML)")->required();
  cmd->add_option("--seed", args->seed, "Seed (overrides the file's seed:)")->check(seed_value());
  add_domain_plugin_option(*cmd, args->plugins);
  cmd->add_option("--dot-dir", args->dot_dir,
                  "Write a DOT snapshot of the tree after every refinement and at the end");
  cmd->add_flag("--svg", args->svg, "Also render every DOT snapshot as SVG (Graphviz)");
  cmd->add_option("--trace", args->trace, "Write the run as JSON Lines");
  cmd->add_option("--html", args->html,
                  "Write the replay page: the world and the tree over time, one HTML file that "
                  "opens offline (three.js from libjs-three, the trees rendered by Graphviz)");
  add_fold_finished_option(*cmd, args->fold_finished);
  cmd->add_option("--trace-poses-hz", args->trace_poses_hz,
                  "World-state samples per simulated second in the trace, besides those at "
                  "every action start/end, halt, event and fault (0: only those)")
      ->check(number_in(0.0, executive::kMaxTickHz))
      ->default_str("5");
  cmd->add_option("--report", args->report, "Write the run report as JSON");
  cmd->add_option("--max-sim-time", args->max_sim_time, "Simulated-time limit in seconds")
      ->check(positive_up_to(executive::kMaxSimTimeLimit));
  cmd->add_flag("--quiet", args->quiet, "Print only the summary");
  cmd->add_flag("--without-disturbances", args->without_disturbances,
                "Leave out the scenario's events and faults, everything else drawn from the seed "
                "as it is (the run's undisturbed twin)");
  cmd->add_option("--executive", args->executive,
                  "pabt (grow the tree where it fails) or replan (the baseline: plan a complete "
                  "sequence, re-plan from scratch when it breaks)")
      ->check(CLI::IsMember({"pabt", "replan"}))
      ->default_str("pabt");
  cmd->add_option("--search-heuristic", args->heuristic,
                  "replan: the plan search's heuristic, add (h_add, the default) or max "
                  "(h_max: optimal plans) or blind")
      ->check(CLI::IsMember({"add", "max", "blind"}))
      ->default_str("add");
  cmd->add_option("--search-weight", args->weight,
                  "replan: f = g + weight * h in the plan search (1: A*)")
      ->check(positive_up_to(1000.0))
      ->default_str("1");
  cmd->footer(
      "Exit code: 0 goal reached, 1 not reached (unachievable, livelock or time limit), 2 bad "
      "input.");
  cmd->callback([args, &exit_code] { exit_code = guarded([&] { return run(*args); }); });
}

}  // namespace pabt::cli
