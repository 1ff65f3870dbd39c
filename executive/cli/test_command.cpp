#include <iomanip>
#include <iostream>
#include <sstream>

#include "executive/cli/commands.hpp"
#include "executive/executive.hpp"
#include "executive/expectations.hpp"
#include "executive/scenario_loader.hpp"

namespace pabt::cli {

namespace {

struct Row {
  std::string scenario, outcome, expected, sim_time, expansions, result, detail;
};

std::string fixed1(double v) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(1) << v << " s";
  return o.str();
}

Row run_one(const std::filesystem::path& file) {
  Row row{file.stem().string(), "-", "-", "-", "-", "FAIL", ""};
  std::ostringstream err;
  try {
    const executive::Scenario s = load(file, std::nullopt);
    row.scenario = s.name;
    executive::Executive exec(s);
    const executive::RunReport r = exec.run();
    row.outcome = std::string(executive::to_string(r.outcome));
    row.sim_time = fixed1(r.sim_time);
    row.expansions = std::to_string(r.expansions());
    executive::Expectations expect = s.expect.value_or(executive::Expectations{});
    if (!s.expect) expect.outcome = executive::Outcome::GoalReached;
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
  return row;
}

}  // namespace

void add_test_command(CLI::App& app, int& exit_code) {
  auto paths = std::make_shared<std::vector<std::string>>();
  CLI::App* cmd =
      app.add_subcommand("test", "Run every scenario against its expect: block and print a table");
  cmd->add_option("PATH", *paths, "Scenario files or folders (searched for *.yaml)")->required();
  cmd->footer("Exit code: 0 when every scenario passes, 1 otherwise.");
  cmd->callback([paths, &exit_code] {
    std::vector<std::filesystem::path> files;
    if (const int rc = guarded([&] {
          files = scenario_files(*paths);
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
    std::vector<Row> rows;
    for (const auto& f : files) {
      rows.push_back(run_one(f));
      std::cerr << "  " << rows.back().scenario << ": " << rows.back().result << "\n";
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
