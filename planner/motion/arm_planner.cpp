#include "planner/motion/arm_planner.hpp"

#include <algorithm>
#include <sstream>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>

#include "planner/motion/ompl_query.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace pabt::planner {
namespace {

using detail::Clock;

std::span<const double> values_of(const ob::State* s, std::size_t n) {
  return {s->as<ob::RealVectorStateSpace::StateType>()->values, n};
}

std::string describe(std::span<const double> q) {
  std::ostringstream out;
  out.precision(3);
  out << "(";
  for (std::size_t i = 0; i < q.size(); ++i)
    out << (i ? ", " : "") << q[i];
  out << ")";
  return out.str();
}

/// Checks one end of the query: empty when it is within the limits and valid, else why not.
std::string problem_with_end(const char* which, std::span<const double> q,
                             const JointLimits& limits, const ArmValidity& is_valid,
                             std::size_t& calls) {
  const std::string name = std::string("the ") + which + " configuration " + describe(q);
  if (!limits.contains(q)) return name + " is outside the joint limits";
  ++calls;
  if (!is_valid(q)) return name + " is in collision";
  return {};
}

}  // namespace

ArmPlan plan_arm_path(std::span<const double> q_start, std::span<const double> q_goal,
                      const JointLimits& limits, const ArmValidity& is_valid,
                      const PlanOptions& options) {
  const auto started = Clock::now();
  ArmPlan plan;
  std::string why = limits.problem();
  if (why.empty() && (q_start.size() != limits.size() || q_goal.size() != limits.size())) {
    why = "the start and goal need one value per joint (" + std::to_string(limits.size()) + ")";
  }
  if (why.empty() && !is_valid) why = "no validity callback was given";
  if (why.empty()) why = detail::problem_with(options);
  if (!why.empty())
    return detail::failed(std::move(plan), PlanFailure::InvalidRequest, why, started);
  if (auto bad = problem_with_end("start", q_start, limits, is_valid, plan.states_checked);
      !bad.empty()) {
    return detail::failed(std::move(plan), PlanFailure::StartInvalid, bad, started);
  }
  if (auto bad = problem_with_end("goal", q_goal, limits, is_valid, plan.states_checked);
      !bad.empty()) {
    return detail::failed(std::move(plan), PlanFailure::GoalInvalid, bad, started);
  }

  const detail::SeededOmplSession session(options.seed);
  const std::size_t dof = limits.size();
  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(dof));
  ob::RealVectorBounds bounds(static_cast<unsigned>(dof));
  bounds.low = limits.lower;
  bounds.high = limits.upper;
  space->setBounds(bounds);
  og::SimpleSetup setup(space);
  const auto si = setup.getSpaceInformation();
  setup.setStateValidityChecker(std::make_shared<detail::CountingChecker>(
      si, [&is_valid, dof](const ob::State* st) { return is_valid(values_of(st, dof)); },
      plan.states_checked));
  si->setStateValidityCheckingResolution(
      std::min(1.0, options.resolution / space->getMaximumExtent()));
  ob::ScopedState<> start(space), goal(space);
  std::copy(q_start.begin(), q_start.end(),
            start->as<ob::RealVectorStateSpace::StateType>()->values);
  std::copy(q_goal.begin(), q_goal.end(), goal->as<ob::RealVectorStateSpace::StateType>()->values);
  setup.setStartAndGoalStates(start, goal);

  const auto outcome = detail::solve_within_budget(setup, options, started, plan.states_checked);
  return detail::finish(std::move(plan), outcome, started,
                        [&](std::vector<std::vector<double>>& path) {
                          for (const ob::State* st : setup.getSolutionPath().getStates()) {
                            const auto q = values_of(st, dof);
                            path.emplace_back(q.begin(), q.end());
                          }
                        });
}

}  // namespace pabt::planner
