// The scaling study: generated rearrangements with N objects and a mover (pabt generate
// rearrangement), run by both executives over a few seeds, one child process per run (the
// batch runner of `pabt batch`). Prints a table per N and executive: success, tree size,
// expansions, complete plans, planning CPU (also per object, per added object and per
// expansion, and the exponent of its growth), wall time. The result lines go to
// OUT/scaling.jsonl (`pabt summarize` plots them).
//
//   pabt_scaling_bench [--objects 1,2,5,10,20,50] [--seeds 1..3] [--executive both]
//                      [--row-length K] [--jobs 2] [--timeout 900] [--out DIR]
//
// --row-length K keeps every row (and so each cube's carry and its bin's crowding) the same at
// every N; without it the rows make a square grid and grow with N.
//
// Figures and the command used for them: bench/README.md, "Measuring the claim".

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <thread>

#include "executive/batch/batch_runner.hpp"
#include "executive/batch/statistics.hpp"
#include "executive/batch/summary.hpp"
#include "executive/batch/text_table.hpp"
#include "executive/generate/rearrangement_scenario.hpp"

namespace {

namespace fs = std::filesystem;
using pabt::batch::format_number;

struct Args {
  std::vector<int> objects = {1, 2, 5, 10, 20, 50};
  std::string seeds = "1..3";
  std::string executive = "both";
  int row_length = 0;  // 0: a square grid
  std::size_t jobs = std::max(1u, std::thread::hardware_concurrency());
  double timeout = 900.0;
  std::string out = "scaling";
  bool markdown = false;
};

std::string scenario_name(int n) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "rearrangement_%02d", n);
  return buf;
}

// The values of one field over the runs with a report.
template <typename F>
std::vector<double> values(const std::vector<pabt::batch::ResultLine>& runs, F field) {
  std::vector<double> v;
  for (const auto& r : runs) {
    if (r.has_report) v.push_back(field(r));
  }
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  CLI::App app{"pabt scaling study: generated rearrangements with N objects, both executives"};
  app.add_option("--objects", a.objects, "Values of N")->delimiter(',');
  app.add_option("--seeds", a.seeds, "Seeds A..B of every N");
  app.add_option("--executive", a.executive, "pabt, replan or both")
      ->check(CLI::IsMember({"pabt", "replan", "both"}));
  app.add_option("--row-length", a.row_length,
                 "Cubes per row and bin at every N (default: a square grid, rows grow with N)")
      ->check(CLI::Range(1, 1000));
  app.add_option("--jobs,-j", a.jobs, "Runs at once");
  app.add_option("--timeout", a.timeout, "Wall-clock limit of one run, seconds");
  app.add_option("--out", a.out, "Folder for the generated files and scaling.jsonl");
  app.add_flag("--markdown", a.markdown, "Print the table as Markdown");
  CLI11_PARSE(app, argc, argv);
  std::sort(a.objects.begin(), a.objects.end());

  try {
    fs::create_directories(a.out);
    std::vector<fs::path> files;
    std::map<std::string, int> n_of;
    for (const int n : a.objects) {
      pabt::generate::RearrangementOptions o;
      o.objects = n;
      o.row_length = a.row_length;
      o.urdf = std::string(PABT_SOURCE_DIR) + "/scenarios/robots/single_arm.urdf";
      const fs::path file = fs::path(a.out) / (scenario_name(n) + ".yaml");
      std::ofstream(file) << pabt::generate::rearrangement_yaml(o);
      files.push_back(file);
      n_of[scenario_name(n)] = n;
    }
    const auto jobs = pabt::batch::make_jobs(files, pabt::batch::parse_seed_range(a.seeds),
                                             pabt::batch::executives_for(a.executive));
    pabt::batch::BatchOptions options;
    options.program = PABT_PROGRAM;
    options.parallel = a.jobs;
    options.timeout_seconds = a.timeout;
    std::vector<pabt::batch::ResultLine> lines;
    std::ofstream results(fs::path(a.out) / "scaling.jsonl");
    pabt::batch::BatchCallbacks cb;
    cb.describe = [](const pabt::batch::Job& j) {
      return pabt::batch::JobInfo{j.file.stem().string(), "goal_reached", ""};
    };
    cb.on_result = [&](const pabt::batch::ResultLine& l) {
      results << pabt::batch::to_json_line(l) << "\n" << std::flush;
      lines.push_back(l);
      std::cerr << "  " << l.scenario << " seed " << l.seed << " " << l.executive << ": "
                << (l.error.empty() ? l.outcome : l.error) << "\n";
    };
    std::cerr << "running " << jobs.size() << " runs, " << a.jobs << " at a time\n";
    pabt::batch::run_batch(jobs, options, cb);

    using A = pabt::batch::TextTable::Align;
    pabt::batch::TextTable table({{"N"},
                                  {"executive", A::Left},
                                  {"runs"},
                                  {"success"},
                                  {"errors"},
                                  {"tree nodes med"},
                                  {"expansions med"},
                                  {"full plans med"},
                                  {"planning CPU med (s)"},
                                  {"per object (ms)"},
                                  {"per added object (ms)"},
                                  {"per expansion med (ms)"},
                                  {"planner CPU med (s)"},
                                  {"per object (ms)"},
                                  {"checks med"},
                                  {"checks per object"},
                                  {"IK solves per object"},
                                  {"sim time med (s)"},
                                  {"wall med (s)"}});
    // Per executive: (N, median planning CPU) and (N, median planner CPU).
    // And (N, median collision checks of all planning): the same growth, counted.
    std::map<std::string, std::vector<std::pair<int, double>>> cpu_by_n, planner_cpu_by_n,
        checks_by_n;
    for (const std::string& e : pabt::batch::executives_for(a.executive)) {
      // The previous N and its median planning CPU; 0 when its runs did not all succeed.
      int previous_n = 0;
      double previous_cpu = 0.0;
      for (const int n : a.objects) {
        std::vector<pabt::batch::ResultLine> runs;
        for (const auto& l : lines) {
          if (l.executive == e && n_of[l.scenario] == n) runs.push_back(l);
        }
        std::size_t ok = 0, errors = 0;
        for (const auto& r : runs) {
          ok += r.success ? 1 : 0;
          errors += r.has_report ? 0 : 1;
        }
        const auto cpu =
            pabt::batch::median(values(runs, [](const auto& r) { return r.planning_cpu_seconds; }));
        const auto planner_cpu =
            pabt::batch::median(values(runs, [](const auto& r) { return r.planner_cpu_seconds; }));
        // Growth is fitted over the N where every run succeeded: a run that ended early spent
        // less than the task needs.
        const bool all_succeeded = !runs.empty() && ok == runs.size();
        if (all_succeeded && cpu && *cpu > 0) cpu_by_n[e].emplace_back(n, *cpu);
        if (all_succeeded && planner_cpu && *planner_cpu > 0)
          planner_cpu_by_n[e].emplace_back(n, *planner_cpu);
        // Collision checks and IK solves of all planning: the work behind the CPU time, which a
        // seed repeats exactly on any machine, so their growth reads without timing noise.
        const auto checks = pabt::batch::median(
            values(runs, [](const auto& r) { return double(r.planning_collision_checks); }));
        const auto ik_solves = pabt::batch::median(
            values(runs, [](const auto& r) { return double(r.planning_ik_solves); }));
        if (all_succeeded && checks && *checks > 0) checks_by_n[e].emplace_back(n, *checks);
        const auto count_per_object = [n](const std::optional<double>& v) {
          return v ? std::optional<double>(*v / n) : std::optional<double>();
        };
        const auto per_object = [n](const std::optional<double>& v) {
          return v ? std::optional<double>(1000.0 * *v / n) : std::optional<double>();
        };
        // What the objects added since the previous N cost each: flat when CPU grows linearly,
        // whatever it costs to start; rising when it grows faster. The log-log exponent below
        // is pulled up by a cheap small N even when these are flat.
        std::optional<double> per_added;
        if (all_succeeded && cpu && previous_n > 0 && n > previous_n)
          per_added = 1000.0 * (*cpu - previous_cpu) / (n - previous_n);
        // The planning CPU per expansion of each run that expanded anything. PA-BT's is nearly
        // all sampling and motion planning, so it says how hard each object's task is: flat
        // when only the number of objects grows.
        std::vector<double> per_expansion;
        for (const auto& r : runs) {
          if (r.has_report && r.expansions > 0)
            per_expansion.push_back(1000.0 * r.planning_cpu_seconds / double(r.expansions));
        }
        previous_n = all_succeeded && cpu ? n : 0;
        previous_cpu = cpu.value_or(0.0);
        table.add_row(
            {std::to_string(n), e, std::to_string(runs.size()),
             std::to_string(ok) + "/" + std::to_string(runs.size()), std::to_string(errors),
             format_number(pabt::batch::median(
                               values(runs, [](const auto& r) { return double(r.tree_nodes); })),
                           0),
             format_number(pabt::batch::median(
                               values(runs, [](const auto& r) { return double(r.expansions); })),
                           0),
             format_number(pabt::batch::median(
                               values(runs, [](const auto& r) { return double(r.full_plans); })),
                           0),
             format_number(cpu, 3), format_number(per_object(cpu), 1), format_number(per_added, 1),
             format_number(pabt::batch::median(per_expansion), 1), format_number(planner_cpu, 3),
             format_number(per_object(planner_cpu), 1), format_number(checks, 0),
             format_number(count_per_object(checks), 0),
             format_number(count_per_object(ik_solves), 0),
             format_number(
                 pabt::batch::median(values(runs, [](const auto& r) { return r.sim_time; })), 0),
             format_number(
                 pabt::batch::median(values(runs, [](const auto& r) { return r.wall_seconds; })),
                 1)});
      }
    }
    std::cout << "\n";
    table.print(std::cout, a.markdown);
    // How CPU grows with N: the exponent k of CPU ~ N^k, the least-squares slope of log CPU
    // over log N (1: linear), over the N whose runs all succeeded.
    const auto exponent = [](const std::vector<std::pair<int, double>>& points) {
      double sx = 0, sy = 0, sxx = 0, sxy = 0;
      for (const auto& [n, c] : points) {
        const double x = std::log(double(n)), y = std::log(c);
        sx += x, sy += y, sxx += x * x, sxy += x * y;
      }
      const double k = double(points.size());
      return (k * sxy - sx * sy) / (k * sxx - sx * sx);
    };
    struct Series {
      const char* name;
      const std::map<std::string, std::vector<std::pair<int, double>>>* points_by_executive;
      const char* value_format;  // how one median reads
    };
    for (const Series& series : {Series{"planning CPU", &cpu_by_n, "%.3f s"},
                                 Series{"planner CPU", &planner_cpu_by_n, "%.3f s"},
                                 Series{"collision checks", &checks_by_n, "%.0f"}}) {
      for (const auto& [e, points] : *series.points_by_executive) {
        if (points.size() < 2) continue;
        std::printf("%s, %s: grows as N^%.2f (least squares over N = %d..%d; median ", e.c_str(),
                    series.name, exponent(points), points.front().first, points.back().first);
        std::printf(series.value_format, points.front().second);
        std::printf(" to ");
        std::printf(series.value_format, points.back().second);
        std::printf(")");
        // The smallest N is the one most unlike the rest (one object: nothing else on its
        // routes), and a log-log fit weighs it as much as all the large N together.
        if (points.size() >= 3) {
          const std::vector<std::pair<int, double>> rest(points.begin() + 1, points.end());
          std::printf("; N^%.2f over N = %d..%d", exponent(rest), rest.front().first,
                      rest.back().first);
        }
        std::printf("\n");
      }
    }
    std::cout << "results: " << (fs::path(a.out) / "scaling.jsonl").string() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "pabt_scaling_bench: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
