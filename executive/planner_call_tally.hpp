#pragma once

#include "planner/manipulation/manipulation_context.hpp"

namespace pabt::executive {

/// What a strategy's planner calls (refinements, plan searches) spent inside the manipulation
/// context: the motion-planning CPU, which the planner's own CPU time already holds (so the run
/// report leaves it out of what the actions spent), and the geometric queries. Each call runs
/// inside a `PlanningScope`, so that its queries count as planning work.
class PlannerCallTally {
 public:
  /// Runs `call()` and adds what it spent; returns what it returned.
  template <class Call>
  auto measure(planner::manipulation::ManipulationContext& ctx, Call&& call) {
    const double motion_before = ctx.stats().planning_cpu_seconds;
    const planner::manipulation::PlanningWork work_before = ctx.stats().planning_work;
    auto result = [&] {
      const planner::manipulation::ManipulationContext::PlanningScope planning(ctx);
      return call();
    }();
    motion_cpu_seconds_ += ctx.stats().planning_cpu_seconds - motion_before;
    work_ += ctx.stats().planning_work - work_before;
    return result;
  }

  double motion_cpu_seconds() const { return motion_cpu_seconds_; }
  const planner::manipulation::PlanningWork& work() const { return work_; }

 private:
  double motion_cpu_seconds_ = 0.0;
  planner::manipulation::PlanningWork work_;
};

}  // namespace pabt::executive
