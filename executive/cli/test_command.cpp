#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "executive/cli/commands.hpp"
#include "executive/cli/flag_checks.hpp"
#include "executive/executive.hpp"
#include "executive/expectations.hpp"
#include "executive/scenario_loader.hpp"

namespace pabt::cli {

namespace {

struct Row {
  std::string scenario, outcome, expected, sim_time, expansions, result, detail;
};

struct TestArgs {
  std::vector<std::string> paths;
  std::vector<std::string> plugins;
  std::string executive = "pabt";
  std::string trace, report, dot_dir;
};

// Where one run's output goes. One run (a file, one executive): the paths as given. Several:
// each run's own, the file's stem and the executive put before the extension
// ("t.jsonl" -> "t.coffee.pabt.jsonl", "dot" -> "dot/coffee.pabt"), so that none overwrites
// another.
std::filesystem::path output_for(const std::string& given, const std::filesystem::path& file,
                                 std::string_view executive, bool several, bool folder) {
  if (given.empty() || !several) return given;
  const std::string run = file.stem().string() + "." + std::string(executive);
  if (folder) return std::filesystem::path(given) / run;
  const std::filesystem::path p(given);
  return p.parent_path() / (p.stem().string() + "." + run + p.extension().string());
}

std::string fixed1(double v) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(1) << v << " s";
  return o.str();
}

Row run_one(const std::filesystem::path& file, const TestArgs& a, executive::ExecutiveKind kind,
            bool several) {
  Row row{file.stem().string(), "-", "-", "-", "-", "FAIL", ""};
  const std::string_view executive = executive::to_string(kind);
  const bool both = a.executive == "both";
  try {
    const executive::Scenario s = load(file, std::nullopt);
    row.scenario = s.name;
    executive::RunOptions options;
    options.domain = &binding_for(s);
    options.executive = kind;
    options.trace_file = output_for(a.trace, file, executive, several, false);
    options.dot_dir = output_for(a.dot_dir, file, executive, several, true);
    const std::filesystem::path report_path = output_for(a.report, file, executive, several, false);
    std::ofstream report_file;  // opened now, so that a bad path fails before the run
    if (!report_path.empty()) report_file = open_output(report_path, "report");
    executive::Executive exec(s, options);
    const executive::RunReport r = exec.run();
    if (report_file.is_open()) {
      report_file << executive::to_json(r);
      if (!report_file.flush()) {
        throw std::runtime_error(report_path.string() + ": cannot write the report");
      }
    }
    row.outcome = std::string(executive::to_string(r.outcome));
    row.sim_time = fixed1(r.sim_time);
    row.expansions = std::to_string(r.expansions());
    const std::optional<executive::Expectations> given = s.expect_for(executive);
    executive::Expectations expect = given.value_or(executive::Expectations{});
    if (!given) expect.outcome = executive::Outcome::GoalReached;
    if (expect.outcome) row.expected = std::string(executive::to_string(*expect.outcome));
    const auto unmet = executive::unmet_expectations(expect, r, exec.tree());
    if (unmet.empty()) {
      row.result = "pass";
    } else {
      row.detail = unmet.front();
      if (unmet.size() > 1) row.detail += " (+" + std::to_string(unmet.size() - 1) + " more)";
    }
  } catch (const std::exception& e) {
    row.outcome = "bad input";
    row.detail = e.what();
  }
  if (both) row.scenario += " (" + std::string(executive) + ")";
  return row;
}

}  // namespace

void add_test_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<TestArgs>();
  CLI::App* cmd =
      app.add_subcommand("test", "Run every scenario against its expect: block and print a table");
  cmd->add_option("PATH", args->paths, "Scenario files or folders (searched for *.yaml)")
      ->required();
  add_domain_plugin_option(*cmd, args->plugins);
  cmd->add_option("--executive", args->executive,
                  "pabt, replan, or both (every file with each; an expect: block describes "
                  "both executives' runs, but for the keys its pabt: or replan: overrides give)")
      ->check(CLI::IsMember({"pabt", "replan", "both"}))
      ->default_str("pabt");
  cmd->add_option("--trace", args->trace,
                  "Write each run as JSON Lines (several runs: FILE.<scenario>.<executive>.jsonl)");
  cmd->add_option("--report", args->report,
                  "Write each run's report as JSON (several runs: "
                  "FILE.<scenario>.<executive>.json)");
  cmd->add_option("--dot-dir", args->dot_dir,
                  "Write DOT snapshots of each run's tree (several runs: "
                  "DIR/<scenario>.<executive>/)");
  cmd->footer(
      "Exit code: 0 when every scenario passes, 1 when one fails, 2 bad input (a plugin or a "
      "folder that cannot be read, no scenario files).");
  cmd->callback([args, &exit_code] {
    std::vector<std::filesystem::path> files;
    if (const int rc = guarded([&] {
          load_domain_plugins(args->plugins);
          files = scenario_files(args->paths);
          return kExitOk;
        });
        rc != kExitOk) {
      exit_code = rc;
      return;
    }
    if (files.empty()) {
      std::cerr << "pabt test: no scenario files (*.yaml) in the given folders\n";
      exit_code = kExitBadInput;
      return;
    }
    std::vector<executive::ExecutiveKind> kinds;
    if (args->executive != "replan") kinds.push_back(executive::ExecutiveKind::Pabt);
    if (args->executive != "pabt") kinds.push_back(executive::ExecutiveKind::Replan);
    const bool several = files.size() * kinds.size() > 1;
    std::vector<Row> rows;
    for (const auto& f : files) {
      for (const executive::ExecutiveKind kind : kinds) {
        rows.push_back(run_one(f, *args, kind, several));
        std::cerr << "  " << rows.back().scenario << ": " << rows.back().result << "\n";
      }
    }
    const Row header{"scenario", "outcome", "expected", "sim time", "expansions", "result", ""};
    std::size_t w[5] = {8, 7, 8, 8, 10};
    for (const Row& r : rows) {
      w[0] = std::max(w[0], r.scenario.size());
      w[1] = std::max(w[1], r.outcome.size());
      w[2] = std::max(w[2], r.expected.size());
      w[3] = std::max(w[3], r.sim_time.size());
    }
    auto print = [&](const Row& r) {
      std::cout << std::left << std::setw(static_cast<int>(w[0])) << r.scenario << "  "
                << std::setw(static_cast<int>(w[1])) << r.outcome << "  "
                << std::setw(static_cast<int>(w[2])) << r.expected << "  " << std::right
                << std::setw(static_cast<int>(w[3])) << r.sim_time << "  "
                << std::setw(static_cast<int>(w[4])) << r.expansions << "  " << r.result;
      if (!r.detail.empty()) std::cout << "  " << r.detail;
      std::cout << "\n";
    };
    print(header);
    int failed = 0;
    for (const Row& r : rows) {
      print(r);
      if (r.result != "pass") ++failed;
    }
    std::cout << rows.size() - static_cast<std::size_t>(failed) << " of " << rows.size()
              << " scenarios passed\n";
    exit_code = rows.empty() ? kExitBadInput : (failed == 0 ? kExitOk : kExitNotReached);
  });
}

}  // namespace pabt::cli
