#include "planner/motion/ompl_query.hpp"

#include <cmath>
#include <functional>
#include <sstream>

#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include "planner/motion/ompl_messages.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace pabt::planner {

std::string_view to_string(PlannerKind kind) {
  switch (kind) {
    case PlannerKind::RRTConnect:
      return "RRTConnect";
    case PlannerKind::RRT:
      return "RRT";
    case PlannerKind::BiTRRT:
      return "BiTRRT";
    case PlannerKind::KPIECE1:
      return "KPIECE1";
  }
  return "unknown planner";
}

std::string_view to_string(PlanFailure failure) {
  switch (failure) {
    case PlanFailure::None:
      return "none";
    case PlanFailure::InvalidRequest:
      return "invalid request";
    case PlanFailure::StartInvalid:
      return "start invalid";
    case PlanFailure::GoalInvalid:
      return "goal invalid";
    case PlanFailure::NoPath:
      return "no path";
  }
  return "unknown failure";
}

namespace detail {
namespace {

std::mutex& query_mutex() {
  static std::mutex m;
  return m;
}

ob::PlannerPtr make_planner(PlannerKind kind, const ob::SpaceInformationPtr& si) {
  switch (kind) {
    case PlannerKind::RRTConnect:
      return std::make_shared<og::RRTConnect>(si);
    case PlannerKind::RRT:
      return std::make_shared<og::RRT>(si);
    case PlannerKind::BiTRRT:
      return std::make_shared<og::BiTRRT>(si);
    case PlannerKind::KPIECE1:
      return std::make_shared<og::KPIECE1>(si);
  }
  return std::make_shared<og::RRTConnect>(si);
}

std::string seconds_text(double s) {
  std::ostringstream out;
  out.precision(3);
  out << s << " s";
  return out.str();
}

// The search has checked its `search_checks` states (a bound is set).
bool checked_enough(const PlanOptions& options, std::size_t checks_before,
                    const std::size_t& states_checked) {
  return options.search_checks > 0 && states_checked - checks_before >= options.search_checks;
}

// Ends the search when `remaining` seconds have passed or it has checked its `search_checks`
// states, whichever comes first. OMPL asks it once per planner iteration, so the search may
// check one iteration's states past the bound: the same ones on every run.
ob::PlannerTerminationCondition search_termination(const PlanOptions& options, double remaining,
                                                   const std::size_t& checks_before,
                                                   const std::size_t& states_checked) {
  const ob::PlannerTerminationCondition on_time = ob::timedPlannerTerminationCondition(remaining);
  if (options.search_checks == 0) return on_time;
  return ob::plannerOrTerminationCondition(
      on_time, ob::PlannerTerminationCondition([&options, &checks_before, &states_checked] {
        return checked_enough(options, checks_before, states_checked);
      }));
}

}  // namespace

SeededOmplSession::SeededOmplSession(std::uint32_t seed) : lock_(query_mutex()) {
  install_ompl_message_handler();
  ompl::RNG::setSeed(seed == 0 ? 1 : seed);
}

std::string problem_with(const PlanOptions& options) {
  if (!(options.time_budget > 0.0) || !std::isfinite(options.time_budget)) {
    return "the time budget must be a positive number of seconds";
  }
  if (!(options.resolution > 0.0) || !std::isfinite(options.resolution)) {
    return "the resolution must be positive";
  }
  return {};
}

SolveOutcome solve_within_budget(og::SimpleSetup& setup, const PlanOptions& options,
                                 Clock::time_point started, const std::size_t& states_checked) {
  SolveOutcome out;
  const std::string planner_name(to_string(options.planner));
  const double remaining = options.time_budget - seconds_since(started);
  if (remaining <= 0.0) {
    out.budget_exhausted = out.out_of_time = true;
    out.failure_reason = "the time budget of " + seconds_text(options.time_budget) +
                         " was spent before planning began";
    return out;
  }
  const std::size_t checks_before_search = states_checked;
  ob::PlannerStatus status;
  try {
    setup.setPlanner(make_planner(options.planner, setup.getSpaceInformation()));
    status =
        setup.solve(search_termination(options, remaining, checks_before_search, states_checked));
  } catch (const ompl::Exception& e) {
    out.invalid_request = true;
    out.failure_reason = planner_name + " refused the problem: " + e.what();
    return out;
  }
  // An approximate solution (RRT and KPIECE1 report the closest they got) ends elsewhere than
  // the goal: for a "robot at X" condition that is no solution at all.
  if (!setup.haveExactSolutionPath()) {
    out.budget_exhausted =
        status == ob::PlannerStatus::TIMEOUT || status == ob::PlannerStatus::APPROXIMATE_SOLUTION;
    out.out_of_time =
        out.budget_exhausted && !checked_enough(options, checks_before_search, states_checked);
    if (!out.budget_exhausted) {
      out.failure_reason = planner_name + " failed: " + status.asString();
    } else if (out.out_of_time) {
      out.failure_reason = "no collision-free path found within the time budget of " +
                           seconds_text(options.time_budget) + " (" + planner_name + ")";
    } else {
      out.failure_reason = "no collision-free path found within " +
                           std::to_string(options.search_checks) + " checked states (" +
                           planner_name + ")";
    }
    return out;
  }
  out.solved = true;
  if (options.simplification == Simplification::None) return out;

  og::PathGeometric& path = setup.getSolutionPath();
  og::PathSimplifier& simplifier = *setup.getPathSimplifier();
  // Bounded by the states it checks, not by the clock: a path found inside the budget is then
  // simplified the same way on any machine and under any load, so a seed repeats its paths and
  // its counts. (With what a time budget leaves, a slow moment cut simplification at a
  // different step, and the rest of the run went another way.)
  const std::size_t checks_before = states_checked;
  const ob::PlannerTerminationCondition enough(
      [&] { return states_checked - checks_before >= options.simplification_checks; });
  if (options.simplification == Simplification::Shortcut) {
    // Each step checks every change it makes, so the path stays valid whenever we stop.
    const std::function<void()> steps[] = {
        [&] { simplifier.reduceVertices(path); }, [&] { simplifier.collapseCloseVertices(path); },
        [&] { simplifier.shortcutPath(path); }, [&] { simplifier.reduceVertices(path); }};
    for (const auto& step : steps) {
      if (enough()) break;
      step();
    }
    out.simplified = true;
    return out;
  }
  const og::PathGeometric raw = path;
  // atLeastOnce = false: no simplification step starts once the bound is reached.
  if (simplifier.simplify(path, enough, /*atLeastOnce=*/false)) {
    out.simplified = true;
  } else {
    path = raw;  // the simplifier could not repair what it did: keep the checked raw path
  }
  return out;
}

}  // namespace detail
}  // namespace pabt::planner
