#pragma once

// `pabt summarize`: the result lines of one or more batches grouped per scenario and
// executive, with the statistics of the claim (success, time to goal, planning effort, and
// planning after disturbances).

#include <cstddef>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "executive/batch/result_line.hpp"

namespace pabt::batch {

/// One event or fault over the runs of a group where it fired, and the planning after it.
struct DisturbanceSummary {
  std::string name;
  std::string type;                       ///< "event" or "fault"
  std::size_t fired = 0;                  ///< runs in which it fired (its first firing counts)
  std::size_t no_expansion_after = 0;     ///< ... and no expansion happened at or after it
  std::size_t no_planner_call_after = 0;  ///< ... and the planner was not called at all
  std::vector<double> times, expansions_after, planner_calls_after, planner_cpu_after, cpu_after;
  std::optional<double> time_median, expansions_after_median, planner_calls_after_median;
  /// CPU seconds at or after it: the planner's; all planning (the actions' motion queries too).
  std::optional<double> planner_cpu_after_median, cpu_after_median;
  double expansions_after_max = 0, planner_calls_after_max = 0;
};

/// The runs of one scenario with one executive.
struct GroupSummary {
  std::string scenario;
  std::string executive;
  std::size_t runs = 0;
  std::size_t successes = 0;  ///< runs that ended with the expected outcome
  std::size_t errors = 0;     ///< runs that gave no report
  double success_rate() const { return runs == 0 ? 0.0 : double(successes) / double(runs); }

  /// Simulated time to the expected outcome, over successful runs (seconds).
  std::vector<double> times_to_goal;
  /// Over the runs with a report (errors aside): planning CPU (seconds), expansions, complete
  /// plans, wall time (seconds).
  std::vector<double> planning_cpu, expansions, full_plans, wall;
  std::optional<double> time_median, time_p95, cpu_median, cpu_p95;
  std::optional<double> expansions_median, full_plans_median, wall_median;
  /// CPU seconds from the first event or fault on, over the runs with a report in which one
  /// fired: what the disturbances cost the planner (and, for PA-BT, the lazy expansion of
  /// parts of the task not reached before), and all planning (the actions' motion queries too).
  std::vector<double> planner_cpu_after_first_disturbance, cpu_after_first_disturbance;
  std::optional<double> planner_cpu_after_first_disturbance_median;
  std::optional<double> cpu_after_first_disturbance_median;
  /// Planning counted in geometric queries, which a seed repeats exactly: all planning's
  /// collision checks over the runs with a report; the planner's collision checks and IK
  /// solves from the first disturbance on.
  std::vector<double> collision_checks, planner_checks_after_first_disturbance,
      planner_ik_after_first_disturbance;
  std::optional<double> collision_checks_median, planner_checks_after_first_disturbance_median,
      planner_ik_after_first_disturbance_median;

  /// Paired with undisturbed twins (the same file, seed and executive run by `pabt batch
  /// --without-disturbances`), over the seeds in which a disturbance fired and both runs gave
  /// a report: what the disturbances added to the planner's work, run minus twin. PA-BT's
  /// expansions of parts of the task not reached before the first disturbance cancel out here;
  /// "after the first disturbance" counts them as the disturbance's.
  std::vector<double> extra_planner_checks, extra_planner_ik, extra_planner_cpu;
  std::optional<double> extra_planner_checks_median, extra_planner_ik_median,
      extra_planner_cpu_median;

  /// Over the runs with a report: every event and fault that fired, by median firing time.
  std::vector<DisturbanceSummary> disturbances;
};

struct Summary {
  /// By scenario name, then pabt, replan, others; of the disturbed runs (undisturbed twins
  /// only enter as the `extra_*` figures).
  std::vector<GroupSummary> groups;
  std::size_t lines = 0;
  std::size_t undisturbed_lines = 0;  ///< of `lines`, the undisturbed twins
  /// Lines with a motion query that failed on its time budget: their counts of collision checks
  /// depend on the machine's speed.
  std::size_t lines_with_motion_timeouts = 0;
  /// Lines whose (file, scenario, seed, executive, undisturbed) came before: overlapping inputs.
  std::size_t duplicates = 0;
  const GroupSummary* find(const std::string& scenario, const std::string& executive) const;
};

/// Groups and counts. The lines may come in any order (shards concatenated in any order):
/// they are sorted by scenario, executive, file and seed first.
Summary summarize(std::vector<ResultLine> lines);

/// Reads JSON Lines files of results; blank lines are skipped. Throws std::runtime_error
/// "FILE:LINE: message" for a line that is not a result.
std::vector<ResultLine> read_result_files(const std::vector<std::string>& files);

/// The table per scenario and executive; the planning after each event and fault; and, where
/// both executives ran a scenario, PA-BT against the baseline.
void print_summary(const Summary& s, std::ostream& out, bool markdown);

/// "12.3" with `digits` decimals, "-" for nothing.
std::string format_number(const std::optional<double>& v, int digits);

}  // namespace pabt::batch
