#pragma once

// Internal to planner/motion: what the base and arm planners share around one OMPL query
// (seeding, the planner, the budget, simplification). Not part of the public API.

#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <utility>

#include <ompl/base/StateValidityChecker.h>

#include "planner/motion/motion_plan.hpp"

namespace ompl::geometric {
class SimpleSetup;
}

namespace pabt::planner::detail {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

/// Held for the whole of one query, from before its SimpleSetup is built until its path has
/// been copied out.
///
/// OMPL seeds each random generator it creates (the planner's, each state sampler's, the path
/// simplifier's, the nearest-neighbour structure's) from one process-wide seed generator, and
/// `ompl::RNG::setSeed` re-seeds that generator. Re-seeding it just before a query builds its
/// objects gives every generator of the query the seed it had in any earlier query with the
/// same seed, since a query creates its generators in the same order every time. The lock
/// keeps two queries (on two threads) from interleaving their draws; OMPL code outside pabt
/// that creates generators concurrently would still break the repeatability.
class SeededOmplSession {
 public:
  explicit SeededOmplSession(std::uint32_t seed);

 private:
  std::unique_lock<std::mutex> lock_;
};

/// Calls a validity check for every state OMPL checks, and counts the calls.
class CountingChecker final : public ompl::base::StateValidityChecker {
 public:
  using Check = std::function<bool(const ompl::base::State*)>;
  CountingChecker(const ompl::base::SpaceInformationPtr& si, Check check, std::size_t& calls)
      : ompl::base::StateValidityChecker(si), check_(std::move(check)), calls_(calls) {}
  bool isValid(const ompl::base::State* s) const override {
    ++calls_;
    return check_(s);
  }

 private:
  Check check_;
  std::size_t& calls_;
};

/// Empty when the options are usable, else what is wrong with them.
std::string problem_with(const PlanOptions& options);

struct SolveOutcome {
  bool solved = false;
  bool simplified = false;
  bool budget_exhausted = false;
  bool out_of_time = false;      ///< the clock ended the search, not `search_checks`
  bool invalid_request = false;  ///< OMPL refused the problem (an exception)
  std::string failure_reason;
};

/// Gives `setup` the planner `options.planner`, solves with what remains of the budget that
/// began at `started`, and simplifies the path (when asked) until it is done or has checked
/// `options.simplification_checks` more states, as `states_checked` (the counter of the
/// setup's `CountingChecker`) counts them. Only an exact solution counts. On success the path
/// is `setup.getSolutionPath()`.
SolveOutcome solve_within_budget(ompl::geometric::SimpleSetup& setup, const PlanOptions& options,
                                 Clock::time_point started, const std::size_t& states_checked);

/// `plan` as a failure, timed from `started`.
template <class Waypoint>
MotionPlan<Waypoint> failed(MotionPlan<Waypoint> plan, PlanFailure failure, std::string reason,
                            Clock::time_point started) {
  plan.success = false;
  plan.path.clear();
  plan.failure = failure;
  plan.failure_reason = std::move(reason);
  plan.planning_time = seconds_since(started);
  return plan;
}

/// `plan` completed from a query's outcome; on success `copy_path(plan.path)` fills the
/// waypoints from the setup's solution path.
template <class Waypoint, class CopyPath>
MotionPlan<Waypoint> finish(MotionPlan<Waypoint> plan, const SolveOutcome& outcome,
                            Clock::time_point started, CopyPath copy_path) {
  plan.simplified = outcome.simplified;
  plan.budget_exhausted = outcome.budget_exhausted;
  plan.out_of_time = outcome.out_of_time;
  if (!outcome.solved) {
    return failed(std::move(plan),
                  outcome.invalid_request ? PlanFailure::InvalidRequest : PlanFailure::NoPath,
                  outcome.failure_reason, started);
  }
  copy_path(plan.path);
  plan.success = true;
  plan.planning_time = seconds_since(started);
  return plan;
}

}  // namespace pabt::planner::detail
