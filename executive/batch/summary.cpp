#include "executive/batch/summary.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <ostream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "executive/batch/statistics.hpp"
#include "executive/batch/text_table.hpp"

namespace pabt::batch {

namespace {

int executive_rank(const std::string& e) {
  if (e == "pabt") return 0;
  if (e == "replan") return 1;
  return 2;
}

std::string percent(std::size_t k, std::size_t n) {
  if (n == 0) return "-";
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(0);
  o << 100.0 * double(k) / double(n) << " %";
  return o.str();
}

std::optional<double> scaled(const std::optional<double>& v, double factor) {
  if (!v) return std::nullopt;
  return *v * factor;
}

void add_disturbances(GroupSummary& g, const ResultLine& l) {
  std::set<std::string> seen;  // a fault that fires twice (slip, count: 2) counts once
  for (const Disturbance& d : l.disturbances) {
    if (!seen.insert(d.name).second) continue;
    auto it = std::find_if(g.disturbances.begin(), g.disturbances.end(),
                           [&](const DisturbanceSummary& x) { return x.name == d.name; });
    if (it == g.disturbances.end()) {
      DisturbanceSummary fresh;
      fresh.name = d.name;
      fresh.type = d.type;
      g.disturbances.push_back(std::move(fresh));
      it = std::prev(g.disturbances.end());
    }
    ++it->fired;
    if (d.expansions_after == 0) ++it->no_expansion_after;
    if (d.planner_calls_after == 0) ++it->no_planner_call_after;
    it->times.push_back(d.time);
    it->expansions_after.push_back(double(d.expansions_after));
    it->planner_calls_after.push_back(double(d.planner_calls_after));
    it->planner_cpu_after.push_back(d.planner_cpu_after);
    it->cpu_after.push_back(d.planning_cpu_after);
  }
  if (const Disturbance* first = l.first_disturbance()) {
    g.planner_cpu_after_first_disturbance.push_back(first->planner_cpu_after);
    g.cpu_after_first_disturbance.push_back(first->planning_cpu_after);
    g.planner_checks_after_first_disturbance.push_back(double(first->planner_checks_after));
    g.planner_ik_after_first_disturbance.push_back(double(first->planner_ik_solves_after));
  }
}

void finish(DisturbanceSummary& d) {
  d.time_median = median(d.times);
  d.expansions_after_median = median(d.expansions_after);
  d.planner_calls_after_median = median(d.planner_calls_after);
  d.planner_cpu_after_median = median(d.planner_cpu_after);
  d.cpu_after_median = median(d.cpu_after);
  for (const double v : d.expansions_after)
    d.expansions_after_max = std::max(d.expansions_after_max, v);
  for (const double v : d.planner_calls_after)
    d.planner_calls_after_max = std::max(d.planner_calls_after_max, v);
}

void finish(GroupSummary& g) {
  for (DisturbanceSummary& d : g.disturbances)
    finish(d);
  std::stable_sort(g.disturbances.begin(), g.disturbances.end(),
                   [](const DisturbanceSummary& a, const DisturbanceSummary& b) {
                     return a.time_median.value_or(0) < b.time_median.value_or(0);
                   });
  g.time_median = median(g.times_to_goal);
  g.time_p95 = percentile(g.times_to_goal, 95);
  g.cpu_median = median(g.planning_cpu);
  g.cpu_p95 = percentile(g.planning_cpu, 95);
  g.expansions_median = median(g.expansions);
  g.full_plans_median = median(g.full_plans);
  g.wall_median = median(g.wall);
  g.planner_cpu_after_first_disturbance_median = median(g.planner_cpu_after_first_disturbance);
  g.cpu_after_first_disturbance_median = median(g.cpu_after_first_disturbance);
  g.collision_checks_median = median(g.collision_checks);
  g.planner_checks_after_first_disturbance_median =
      median(g.planner_checks_after_first_disturbance);
  g.planner_ik_after_first_disturbance_median = median(g.planner_ik_after_first_disturbance);
  g.extra_planner_checks_median = median(g.extra_planner_checks);
  g.extra_planner_ik_median = median(g.extra_planner_ik);
  g.extra_planner_cpu_median = median(g.extra_planner_cpu);
}

using RunKey = std::tuple<std::string, std::string, std::uint64_t, std::string>;
RunKey run_key(const ResultLine& l) {
  return {l.file, l.scenario, l.seed, l.executive};
}

// A disturbed run against its undisturbed twin: the planner's work the disturbances added.
void add_extra_work(GroupSummary& g, const ResultLine& run, const ResultLine& twin) {
  if (!twin.has_report || run.first_disturbance() == nullptr) return;
  const auto minus = [](std::size_t a, std::size_t b) { return double(a) - double(b); };
  g.extra_planner_checks.push_back(
      minus(run.planner_collision_checks, twin.planner_collision_checks));
  g.extra_planner_ik.push_back(minus(run.planner_ik_solves, twin.planner_ik_solves));
  g.extra_planner_cpu.push_back(run.planner_cpu_seconds - twin.planner_cpu_seconds);
}

std::optional<double> ratio_of(const std::optional<double>& a, const std::optional<double>& b) {
  return a && b && *b > 0 ? std::optional<double>(*a / *b) : std::nullopt;
}

std::string times(const std::optional<double>& v) {
  return v ? format_number(v, 2) + "×" : "-";
}

// What the disturbances cost each executive's planner, run minus undisturbed twin, where both
// executives have such pairs.
void print_extra_work(const Summary& s, std::ostream& out, bool markdown) {
  using A = TextTable::Align;
  TextTable table({{"scenario", A::Left},
                   {"pairs pabt / replan"},
                   {"extra planner checks med pabt"},
                   {"replan"},
                   {"pabt / replan"},
                   {"extra planner IK solves med pabt"},
                   {"replan"},
                   {"pabt / replan"},
                   {"extra planner CPU med (ms) pabt"},
                   {"replan"},
                   {"pabt / replan"}});
  bool any = false;
  for (const GroupSummary& p : s.groups) {
    if (p.executive != "pabt" || p.extra_planner_checks.empty()) continue;
    const GroupSummary* r = s.find(p.scenario, "replan");
    if (r == nullptr || r->extra_planner_checks.empty()) continue;
    any = true;
    table.add_row({p.scenario,
                   std::to_string(p.extra_planner_checks.size()) + " / " +
                       std::to_string(r->extra_planner_checks.size()),
                   format_number(p.extra_planner_checks_median, 0),
                   format_number(r->extra_planner_checks_median, 0),
                   times(ratio_of(p.extra_planner_checks_median, r->extra_planner_checks_median)),
                   format_number(p.extra_planner_ik_median, 0),
                   format_number(r->extra_planner_ik_median, 0),
                   times(ratio_of(p.extra_planner_ik_median, r->extra_planner_ik_median)),
                   format_number(scaled(p.extra_planner_cpu_median, 1000.0), 1),
                   format_number(scaled(r->extra_planner_cpu_median, 1000.0), 1),
                   times(ratio_of(p.extra_planner_cpu_median, r->extra_planner_cpu_median))});
  }
  if (!any) return;
  out << "\n";
  table.print(out, markdown);
  out << (markdown ? "\n" : "")
      << "extra: a run's planner work minus that of its undisturbed twin (the same file, seed "
      << "and executive with the events and faults left out: pabt batch "
      << "--without-disturbances), over the seeds in which a disturbance fired; med: the "
      << "median of those differences. Parts of the task that PA-BT expands only after a "
      << "disturbance cancel out; a negative figure is work the disturbance saved (an object "
      << "taken away need not be planned for).\n";
}

}  // namespace

std::string format_number(const std::optional<double>& v, int digits) {
  if (!v) return "-";
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(digits);
  o << *v;
  return o.str();
}

const GroupSummary* Summary::find(const std::string& scenario, const std::string& executive) const {
  for (const GroupSummary& g : groups) {
    if (g.scenario == scenario && g.executive == executive) return &g;
  }
  return nullptr;
}

Summary summarize(std::vector<ResultLine> lines) {
  // The order of the input must not matter: shards may be concatenated in any order.
  std::sort(lines.begin(), lines.end(), [](const ResultLine& a, const ResultLine& b) {
    return std::tie(a.scenario, a.executive, a.file, a.seed, a.job) <
           std::tie(b.scenario, b.executive, b.file, b.seed, b.job);
  });
  Summary s;
  s.lines = lines.size();
  using Key = std::tuple<std::string, int, std::string>;  // scenario, executive rank, executive
  std::map<Key, GroupSummary> groups;
  std::set<std::pair<RunKey, bool>> seen;
  std::map<RunKey, const ResultLine*> twins;
  for (const ResultLine& l : lines) {
    if (!seen.emplace(run_key(l), l.undisturbed).second) ++s.duplicates;
    if (l.has_report && l.motion_timeouts > 0) ++s.lines_with_motion_timeouts;
    if (l.undisturbed) {
      ++s.undisturbed_lines;
      twins.emplace(run_key(l), &l);
    }
  }
  for (const ResultLine& l : lines) {
    if (l.undisturbed) continue;
    GroupSummary& g = groups[{l.scenario, executive_rank(l.executive), l.executive}];
    g.scenario = l.scenario;
    g.executive = l.executive;
    ++g.runs;
    if (!l.has_report) {
      ++g.errors;
      continue;
    }
    if (l.success) {
      ++g.successes;
      g.times_to_goal.push_back(l.sim_time);
    }
    g.planning_cpu.push_back(l.planning_cpu_seconds);
    g.expansions.push_back(double(l.expansions));
    g.full_plans.push_back(double(l.full_plans));
    g.wall.push_back(l.wall_seconds);
    g.collision_checks.push_back(double(l.planning_collision_checks));
    add_disturbances(g, l);
    if (const auto twin = twins.find(run_key(l)); twin != twins.end())
      add_extra_work(g, l, *twin->second);
  }
  for (auto& [key, g] : groups) {
    finish(g);
    s.groups.push_back(std::move(g));
  }
  return s;
}

std::vector<ResultLine> read_result_files(const std::vector<std::string>& files) {
  std::vector<ResultLine> lines;
  for (const std::string& file : files) {
    std::ifstream in(file);
    if (!in) throw std::runtime_error(file + ": cannot open the results file");
    std::string text;
    for (int n = 1; std::getline(in, text); ++n) {
      if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
      try {
        lines.push_back(parse_result_line(text));
      } catch (const std::exception& e) {
        throw std::runtime_error(file + ":" + std::to_string(n) +
                                 ": not a batch result: " + e.what());
      }
    }
  }
  return lines;
}

void print_summary(const Summary& s, std::ostream& out, bool markdown) {
  using A = TextTable::Align;
  TextTable table({{"scenario", A::Left},
                   {"executive", A::Left},
                   {"runs"},
                   {"success"},
                   {"errors"},
                   {"time med (s)"},
                   {"time p95 (s)"},
                   {"expansions med"},
                   {"full plans med"},
                   {"CPU med (ms)"},
                   {"CPU p95 (ms)"},
                   {"wall med (s)"}});
  for (const GroupSummary& g : s.groups) {
    table.add_row({g.scenario, g.executive, std::to_string(g.runs), percent(g.successes, g.runs),
                   std::to_string(g.errors), format_number(g.time_median, 1),
                   format_number(g.time_p95, 1), format_number(g.expansions_median, 1),
                   format_number(g.full_plans_median, 1),
                   format_number(scaled(g.cpu_median, 1000.0), 1),
                   format_number(scaled(g.cpu_p95, 1000.0), 1), format_number(g.wall_median, 2)});
  }
  table.print(out, markdown);
  const char* note = markdown ? "\n" : "";
  out << note << s.lines - s.undisturbed_lines << " runs";
  if (s.undisturbed_lines > 0) out << " (and " << s.undisturbed_lines << " undisturbed twins)";
  out << ". success: the scenario's expected outcome (expect: outcome:, "
      << "goal_reached when none); time: simulated seconds to it, over successful runs; "
      << "CPU: planning CPU of a run (refinements and the motion planning of actions); "
      << "med: median; p95: nearest-rank 95th percentile.\n";
  if (s.duplicates > 0) {
    out << "warning: " << s.duplicates
        << " lines repeat a (file, scenario, seed, executive) of an earlier line: overlapping "
           "inputs?\n";
  }

  // Planning after each event and fault: the claim is that PA-BT's tree absorbs what the
  // world does without calling the planner again.
  TextTable after({{"scenario", A::Left},
                   {"executive", A::Left},
                   {"event or fault", A::Left},
                   {"t med (s)"},
                   {"fired"},
                   {"no expansion after"},
                   {"no planner call after"},
                   {"expansions after med"},
                   {"expansions after max"},
                   {"planner calls after med"},
                   {"planner calls after max"},
                   {"planner CPU after med (ms)"},
                   {"CPU after med (ms)"}});
  bool any_after = false;
  for (const GroupSummary& g : s.groups) {
    for (const DisturbanceSummary& d : g.disturbances) {
      any_after = true;
      after.add_row({g.scenario, g.executive, d.name + " (" + d.type + ")",
                     format_number(d.time_median, 1), std::to_string(d.fired),
                     std::to_string(d.no_expansion_after) + "/" + std::to_string(d.fired),
                     std::to_string(d.no_planner_call_after) + "/" + std::to_string(d.fired),
                     format_number(d.expansions_after_median, 1),
                     format_number(d.expansions_after_max, 0),
                     format_number(d.planner_calls_after_median, 1),
                     format_number(d.planner_calls_after_max, 0),
                     format_number(scaled(d.planner_cpu_after_median, 1000.0), 1),
                     format_number(scaled(d.cpu_after_median, 1000.0), 1)});
    }
  }
  if (any_after) {
    out << "\n";
    after.print(out, markdown);
    out << note << "after: at or after the event's or fault's time in the same run; planner "
        << "calls: PA-BT's refinements of any kind (expansions, re-samples, retries), the "
        << "baseline's plan searches; expansions: literals expanded; planner CPU: theirs; "
        << "CPU: all planning (the motion queries of the actions started too); expansions after "
        << "a disturbance may be parts of the task not reached before it (PA-BT expands "
        << "lazily): the result lines list them (disturbances[].expanded_after).\n";
  }

  // PA-BT against the baseline, where both ran a scenario.
  TextTable compare({{"scenario", A::Left},
                     {"success pabt"},
                     {"success replan"},
                     {"errors replan"},
                     {"pabt ≥ replan"},
                     {"CPU med pabt / replan"},
                     {"planner CPU after 1st disturbance med pabt / replan"},
                     {"CPU after 1st disturbance med pabt / replan"},
                     {"checks med pabt / replan"},
                     {"planner checks after 1st disturbance med pabt / replan"},
                     {"planner IK solves after 1st disturbance med pabt / replan"},
                     {"full plans med replan"}});
  bool any = false;
  std::set<std::string> scenarios;
  for (const GroupSummary& g : s.groups)
    scenarios.insert(g.scenario);
  for (const std::string& name : scenarios) {
    const GroupSummary* p = s.find(name, "pabt");
    const GroupSummary* r = s.find(name, "replan");
    if (p == nullptr || r == nullptr) continue;
    any = true;
    const std::optional<double> ratio = ratio_of(p->cpu_median, r->cpu_median);
    const std::optional<double> planner_ratio_after =
        ratio_of(p->planner_cpu_after_first_disturbance_median,
                 r->planner_cpu_after_first_disturbance_median);
    const std::optional<double> ratio_after =
        ratio_of(p->cpu_after_first_disturbance_median, r->cpu_after_first_disturbance_median);
    compare.add_row({name, percent(p->successes, p->runs), percent(r->successes, r->runs),
                     std::to_string(r->errors) + "/" + std::to_string(r->runs),
                     p->success_rate() >= r->success_rate() ? "yes" : "NO", times(ratio),
                     times(planner_ratio_after), times(ratio_after),
                     times(ratio_of(p->collision_checks_median, r->collision_checks_median)),
                     times(ratio_of(p->planner_checks_after_first_disturbance_median,
                                    r->planner_checks_after_first_disturbance_median)),
                     times(ratio_of(p->planner_ik_after_first_disturbance_median,
                                    r->planner_ik_after_first_disturbance_median)),
                     format_number(r->full_plans_median, 1)});
  }
  if (any) {
    out << "\n";
    compare.print(out, markdown);
    out << note << "checks, IK solves: the geometric queries of planning, counted; a seed "
        << "repeats them exactly except in a run with a motion query that failed on its time "
        << "budget (" << s.lines_with_motion_timeouts << " of " << s.lines
        << " runs here: motion_timeouts in the result lines).\n";
  }
  print_extra_work(s, out, markdown);
}

}  // namespace pabt::batch
