#pragma once

// What a motion query that its bound of checked states ended looks like, base or arm.

#include <gtest/gtest.h>

#include <cstddef>
#include <string>

#include "planner/motion/motion_plan.hpp"

namespace pabt::planner::testing {

/// `plan` failed with no path because its search checked `bound` states
/// (`PlanOptions::search_checks`), not because the clock ran out: at least the bound, and at
/// most one planner iteration's states past it.
template <class Waypoint>
void expect_failed_on_search_checks(const MotionPlan<Waypoint>& plan, std::size_t bound) {
  EXPECT_FALSE(plan.success);
  EXPECT_EQ(plan.failure, PlanFailure::NoPath);
  EXPECT_TRUE(plan.budget_exhausted);
  EXPECT_FALSE(plan.out_of_time);
  EXPECT_NE(plan.failure_reason.find("within " + std::to_string(bound) + " checked states"),
            std::string::npos)
      << plan.failure_reason;
  EXPECT_GE(plan.states_checked, bound);
  EXPECT_LT(plan.states_checked, 2 * bound);
}

}  // namespace pabt::planner::testing
