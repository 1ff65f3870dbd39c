// run_office FILE [--seed S] [--executive pabt|replan] [--trace T.jsonl] [--dot DIR]
//             [--report R.json]
//
// Runs a scenario of the office domain (office_binding.hpp) through pabt's executive, as
// `pabt run` and `pabt test` do for the built-in domain: the same run loop, trace, DOT
// snapshots, run report and `expect:` checks. Prints the outcome and each unmet expectation.
// Exits 0 when the run meets the file's `expect:` block (the goal reached, without one), 1
// when not, 2 for a bad file or bad arguments.

#include <pabt/executive/executive.hpp>
#include <pabt/executive/expectations.hpp>
#include <pabt/executive/run_report.hpp>
#include <pabt/executive/scenario_loader.hpp>

#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>

#include "office_binding.hpp"

namespace {

int usage() {
  std::cerr << "usage: run_office FILE [--seed S] [--executive pabt|replan] [--trace T.jsonl] "
               "[--dot DIR] [--report R.json]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  const std::string file = argv[1];
  std::optional<std::uint64_t> seed;
  std::filesystem::path report_file;
  pabt::executive::RunOptions options;
  options.domain = &office::office_binding();
  for (int i = 2; i < argc; i += 2) {
    if (i + 1 >= argc) return usage();
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--seed") {
      seed = std::stoull(value);
    } else if (flag == "--executive" && (value == "pabt" || value == "replan")) {
      options.executive = value == "replan" ? pabt::executive::ExecutiveKind::Replan
                                            : pabt::executive::ExecutiveKind::Pabt;
    } else if (flag == "--trace") {
      options.trace_file = value;
    } else if (flag == "--dot") {
      options.dot_dir = value;
    } else if (flag == "--report") {
      report_file = value;
    } else {
      return usage();
    }
  }

  try {
    const pabt::executive::Scenario scenario =
        pabt::executive::load_scenario(file, office::office_binding().load_options(seed));
    pabt::executive::Executive executive(scenario, options);
    const pabt::executive::RunReport report = executive.run();
    std::cout << report.scenario << ": " << pabt::executive::to_string(report.outcome) << " after "
              << report.sim_time << " s simulated, " << report.expansions() << " expansions, "
              << report.actions.size() << " action events, " << report.dot_files.size()
              << " DOT snapshots\n";
    if (!report_file.empty()) std::ofstream(report_file) << pabt::executive::to_json(report);

    // The expect: block as it reads for this executive (its replan: overrides, if any).
    const std::optional<pabt::executive::Expectations> given =
        scenario.expect_for(pabt::executive::to_string(options.executive));
    pabt::executive::Expectations expect = given.value_or(pabt::executive::Expectations{});
    if (!given) expect.outcome = pabt::executive::Outcome::GoalReached;
    const auto unmet = pabt::executive::unmet_expectations(expect, report, executive.tree());
    for (const std::string& u : unmet)
      std::cout << "unmet: " << u << "\n";
    std::cout << (unmet.empty() ? "expectations met\n" : "expectations NOT met\n");
    return unmet.empty() ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}
