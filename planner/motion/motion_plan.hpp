#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace pabt::planner {

/// The OMPL planners a query can use. All of them stop at their first solution, so a query's
/// result depends on the seed and not on how fast the machine is (see `PlanOptions::seed`).
enum class PlannerKind {
  RRTConnect,  ///< bidirectional RRT: the default, fastest on the scenes pabt plans in
  RRT,         ///< single-tree RRT with goal bias
  BiTRRT,      ///< bidirectional transition-based RRT
  KPIECE1,     ///< projection-based exploration; good in narrow passages of low dimension
};

std::string_view to_string(PlannerKind kind);

/// What happens to the planner's raw path (RRT paths zig-zag; a controller following one
/// wastes time and battery). Every change to the path is checked like the path itself.
enum class Simplification {
  None,      ///< the planner's path as it is
  Shortcut,  ///< vertex reduction and one round of shortcutting: straight segments, a few
             ///< hundred extra checks
  Full,      ///< OMPL's PathSimplifier::simplify: repeated shortcutting and B-spline smoothing;
             ///< shorter and smoother still, for several times the checks of Shortcut
};

/// How one motion-planning query runs.
struct PlanOptions {
  /// Wall-clock budget for finding a path (input checks and planning), seconds. A query that
  /// finds no path in it fails with `PlanFailure::NoPath`; its search never runs longer than
  /// this by more than one planner iteration. Simplification is not part of it: see
  /// `simplification_checks`.
  double time_budget = 0.5;
  /// The most states the search for a path may check; 0: no bound, the search ends on
  /// `time_budget` alone. A query that has checked this many without a path fails with
  /// `PlanFailure::NoPath`, the same way on any machine and under any load: a sampling planner
  /// cannot prove that there is no path, so a query that has none runs to its budget, and a
  /// budget of work makes what it checked (and every count after it) repeat. With a bound set,
  /// `time_budget` is the backstop for a machine too slow to reach it.
  std::size_t search_checks = 0;
  /// Seeds every random draw of the query. Two queries with the same inputs and seed return
  /// the same path, whatever ran between them, provided neither search was ended by the clock
  /// (it found its path, or checked `search_checks` states, inside its time budget). 0 is
  /// treated as 1 (OMPL rejects a zero seed).
  std::uint32_t seed = 1;
  /// The longest motion accepted between two validity checks: metres of base travel for the
  /// base planner, radians (Euclidean norm in joint space) for the arm planner. A callback
  /// that keeps a clearance of at least half this makes the continuous path safe.
  double resolution = 0.05;
  PlannerKind planner = PlannerKind::RRTConnect;
  /// Applied to the path found, until done or until `simplification_checks` is reached.
  Simplification simplification = Simplification::Full;
  /// The most states simplification checks: no step of it starts once it has checked this
  /// many (the step that crosses it finishes, so the path stays valid). A bound on work rather
  /// than time, so that the path, and every count after it, is the same on any machine and
  /// under any load. In the scenario library a Full simplification checks about 3 000 states
  /// (median) and at most about 50 000 (a seven-joint arm at 2.5 mrad); at under 10 µs a
  /// check, this bound costs under a second.
  std::size_t simplification_checks = 100'000;
};

/// Why a query failed.
enum class PlanFailure {
  None,            ///< it did not: a path was found
  InvalidRequest,  ///< bad bounds, limits, sizes or options; nothing was planned
  StartInvalid,    ///< the start is out of bounds or in collision
  GoalInvalid,     ///< the goal (every sampled goal of a region) is out of bounds or in collision
  NoPath,          ///< no path was found within the search's budget (`search_checks` or time)
};

std::string_view to_string(PlanFailure failure);

/// The result of a query. `Waypoint` is `world::Pose2` for the base and one joint vector for
/// the arm.
template <class Waypoint>
struct MotionPlan {
  bool success = false;
  /// From the start to the goal, both included; consecutive waypoints are joined by straight
  /// lines (shortest rotation for headings) that were checked at `PlanOptions::resolution`.
  /// Empty on failure.
  std::vector<Waypoint> path;
  double planning_time = 0.0;      ///< seconds, the whole query
  std::size_t states_checked = 0;  ///< calls to the validity callback
  bool simplified = false;         ///< the path went through the simplification asked for (or as
                                   ///< much of it as `PlanOptions::simplification_checks` allows)
  bool budget_exhausted = false;   ///< the search's budget (`search_checks` or the time budget)
                                   ///< ran out before a path was found
  /// It was the time budget that ran out: how many states the search checked, and so every
  /// count after it, depends on the machine's speed and load.
  bool out_of_time = false;
  PlanFailure failure = PlanFailure::None;
  std::string failure_reason;  ///< empty on success; a sentence for logs and run reports
};

}  // namespace pabt::planner
