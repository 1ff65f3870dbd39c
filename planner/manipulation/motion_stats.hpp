#pragma once

// The manipulation domain's counts of geometric work, apart from the context that keeps them
// (manipulation_context.hpp), so that the run report (executive/run_report.hpp) and what reads
// it need none of the world's headers.

#include <cstddef>

#include "planner/tally.hpp"

namespace pabt::planner::manipulation {

using planner::operator+=;  // found by argument-dependent lookup for the tallies here
using planner::operator-;

/// Geometric queries made while planning: robot configurations checked against the world, and
/// IK solves. Unlike CPU time they are the same on every run of a seed, so growth and ratios
/// read from them without a machine's noise.
struct PlanningWork {
  std::size_t collision_checks = 0;
  std::size_t ik_solves = 0;

  /// `+=` and `-` field by field (planner/tally.hpp).
  static constexpr auto fields() {
    return std::tuple{&PlanningWork::collision_checks, &PlanningWork::ik_solves};
  }
  bool operator==(const PlanningWork&) const = default;
};

/// Counts of the geometric work the domain did, for the run report.
struct MotionStats {
  std::size_t base_plans = 0;
  std::size_t arm_plans = 0;
  std::size_t failed_plans = 0;
  /// Failed queries that the clock ended (`MotionPlan::out_of_time`): the time budget, a
  /// backstop, ran out before `DomainParams::motion_search_checks` did. How many states they
  /// checked depends on the machine's speed, so a run with one may not repeat its counts, or
  /// what it did after that query, exactly. Queries that fail on the bound of checks are in
  /// `failed_plans` alone.
  std::size_t timed_out_plans = 0;
  std::size_t ik_queries = 0;
  double planning_cpu_seconds = 0.0;
  /// The geometric queries made while planning, inside a `PlanningScope`: refinements, plan
  /// searches, and the motion queries actions make as they start.
  PlanningWork planning_work;
};

}  // namespace pabt::planner::manipulation
