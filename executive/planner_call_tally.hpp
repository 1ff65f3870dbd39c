#pragma once

#include "executive/domain_binding.hpp"

namespace pabt::executive {

/// What a strategy's planner calls (refinements, plan searches) spent inside the domain: the
/// motion-planning CPU, which the planner's own CPU time already holds (so the run report
/// leaves it out of what the actions spent), and the geometric queries. Each call runs between
/// the domain's `planning_begins()` and `planning_ends()`, so that its queries count as
/// planning work.
class PlannerCallTally {
 public:
  /// Runs `call()` and adds what it spent; returns what it returned.
  template <class Call>
  auto measure(BoundDomain& domain, Call&& call) {
    const planner::manipulation::MotionStats before = domain.motion_stats();
    auto result = [&] {
      const Planning planning(domain);
      return call();
    }();
    const planner::manipulation::MotionStats after = domain.motion_stats();
    motion_cpu_seconds_ += after.planning_cpu_seconds - before.planning_cpu_seconds;
    work_ += after.planning_work - before.planning_work;
    return result;
  }

  double motion_cpu_seconds() const { return motion_cpu_seconds_; }
  const planner::manipulation::PlanningWork& work() const { return work_; }

 private:
  // planning_begins() ... planning_ends(), also when the call throws.
  struct Planning {
    explicit Planning(BoundDomain& d) : domain(d) { domain.planning_begins(); }
    ~Planning() { domain.planning_ends(); }
    Planning(const Planning&) = delete;
    Planning& operator=(const Planning&) = delete;
    BoundDomain& domain;
  };

  double motion_cpu_seconds_ = 0.0;
  planner::manipulation::PlanningWork work_;
};

}  // namespace pabt::executive
