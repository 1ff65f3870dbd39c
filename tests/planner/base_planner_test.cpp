// Base motion planning in SE(2): a path around a wall whose every interpolated pose is free; a
// start boxed in by four walls fails within its budget of time or of checked states (the
// latter the same way on every run); the same seed gives the same path;
// requests that cannot be planned fail at once with the right reason; "move near X".

#include <gtest/gtest.h>

#include "failed_on_search_checks.hpp"
#include "planar_obstacles.hpp"
#include "planner/motion/base_planner.hpp"

namespace pabt::planner {
namespace {

using testing::densify;
using testing::PlanarObstacles;
using testing::Rect;
using world::Pose2;

constexpr double kRadius = 0.25;      // the disc-shaped base
constexpr double kResolution = 0.05;  // PlanOptions::resolution in these tests

// A 6 m square room split by a wall from the bottom to y = 1.5: the way round is over the top.
struct WallScene : ::testing::Test {
  PlanarObstacles obstacles{{Rect{{-0.1, -3.0}, {0.1, 1.5}}}};
  PlanarBounds bounds{{-3.0, -3.0}, {3.0, 3.0}};
  Pose2 start{-2.0, -1.0, 0.0};
  Pose2 goal{2.0, -1.0, M_PI / 2};
  PlanOptions options{.time_budget = 1.0, .seed = 7, .resolution = kResolution};

  // What the planner checks: the disc plus half the resolution, which keeps the continuous
  // motion between two checks clear of the walls (see PlanOptions::resolution).
  BaseValidity validity() const {
    return [this](const Pose2& p) { return obstacles.disc_free(p, kRadius + kResolution / 2); };
  }
  // Every pose along the path, 5 mm apart, checked against the disc alone.
  void expect_path_free(const BasePlan& plan) const {
    ASSERT_GE(plan.path.size(), 2u);
    for (const Pose2& p : densify(plan.path, 0.005)) {
      ASSERT_TRUE(obstacles.disc_free(p, kRadius)) << "(" << p.x << ", " << p.y << ")";
      ASSERT_TRUE(bounds.contains(p));
    }
  }
};

void expect_same_pose(const Pose2& a, const Pose2& b) {
  EXPECT_NEAR(a.x, b.x, 1e-9);
  EXPECT_NEAR(a.y, b.y, 1e-9);
  EXPECT_NEAR(world::wrap_angle(a.theta - b.theta), 0.0, 1e-9);
}

TEST_F(WallScene, StraightLineIsBlockedSoThePlannerMustGoRound) {
  bool blocked = false;
  for (const Pose2& p : densify({start, goal}, 0.01))
    blocked |= !obstacles.disc_free(p, kRadius);
  EXPECT_TRUE(blocked);
}

TEST_F(WallScene, FindsAPathAroundTheWallWhoseEveryPoseIsFree) {
  const BasePlan plan = plan_base_path(start, goal, bounds, validity(), options);
  ASSERT_TRUE(plan.success) << plan.failure_reason;
  EXPECT_EQ(plan.failure, PlanFailure::None);
  EXPECT_TRUE(plan.failure_reason.empty());
  expect_same_pose(plan.path.front(), start);
  expect_same_pose(plan.path.back(), goal);
  expect_path_free(plan);
  EXPECT_TRUE(plan.simplified);
  EXPECT_FALSE(plan.budget_exhausted);
  EXPECT_GT(plan.states_checked, 2u);
  EXPECT_LE(plan.planning_time, options.time_budget);
  const bool over_the_top =
      std::any_of(plan.path.begin(), plan.path.end(), [](const Pose2& p) { return p.y > 1.5; });
  EXPECT_TRUE(over_the_top);
}

TEST_F(WallScene, SimplificationShortensThePathAndKeepsItFree) {
  auto length = [](const BasePlan& plan) {
    double l = 0.0;
    for (std::size_t i = 0; i + 1 < plan.path.size(); ++i) {
      l += world::planar_distance(plan.path[i], plan.path[i + 1]);
    }
    return l;
  };
  auto plan_with = [&](Simplification s) {
    PlanOptions o = options;
    o.simplification = s;
    return plan_base_path(start, goal, bounds, validity(), o);
  };
  const BasePlan raw = plan_with(Simplification::None);
  const BasePlan shortcut = plan_with(Simplification::Shortcut);
  const BasePlan full = plan_with(Simplification::Full);
  ASSERT_TRUE(raw.success && shortcut.success && full.success);
  EXPECT_FALSE(raw.simplified);
  EXPECT_TRUE(shortcut.simplified && full.simplified);
  // The same seed gives the same raw path in all three, so the lengths compare.
  EXPECT_LT(length(shortcut), length(raw));
  EXPECT_LE(length(full), length(shortcut) + 1e-9);
  EXPECT_LT(raw.states_checked, shortcut.states_checked);
  EXPECT_LT(shortcut.states_checked, full.states_checked);
  expect_path_free(raw);
  expect_path_free(shortcut);
}

TEST_F(WallScene, SameSeedGivesTheSamePathWhateverRanBetween) {
  const BasePlan first = plan_base_path(start, goal, bounds, validity(), options);
  PlanOptions other = options;
  other.seed = 8;
  const BasePlan different = plan_base_path(start, goal, bounds, validity(), other);
  const BasePlan again = plan_base_path(start, goal, bounds, validity(), options);
  ASSERT_TRUE(first.success && different.success && again.success);
  EXPECT_EQ(first.path, again.path);  // exactly, not approximately
  EXPECT_EQ(first.states_checked, again.states_checked);
  EXPECT_NE(first.path, different.path) << "the seed should matter";
}

TEST_F(WallScene, EveryPlannerKindFindsAFreePath) {
  for (const PlannerKind kind :
       {PlannerKind::RRTConnect, PlannerKind::RRT, PlannerKind::BiTRRT, PlannerKind::KPIECE1}) {
    PlanOptions o = options;
    o.planner = kind;
    const BasePlan plan = plan_base_path(start, goal, bounds, validity(), o);
    ASSERT_TRUE(plan.success) << to_string(kind) << ": " << plan.failure_reason;
    expect_same_pose(plan.path.back(), goal);
    expect_path_free(plan);
  }
}

TEST_F(WallScene, StartEnclosedByFourWallsFailsCleanlyWithinTheBudget) {
  PlanarObstacles boxed = obstacles;
  boxed.add_ring({-2.0, -1.0}, 0.5, 0.1);  // 1 m square cell round the start
  const BaseValidity valid = [&](const Pose2& p) {
    return boxed.disc_free(p, kRadius + kResolution / 2);
  };
  PlanOptions o = options;
  o.time_budget = 0.2;
  const BasePlan plan = plan_base_path(start, goal, bounds, valid, o);
  EXPECT_FALSE(plan.success);
  EXPECT_EQ(plan.failure, PlanFailure::NoPath);
  EXPECT_TRUE(plan.path.empty());
  EXPECT_TRUE(plan.budget_exhausted);
  EXPECT_TRUE(plan.out_of_time);
  EXPECT_NE(plan.failure_reason.find("time budget"), std::string::npos) << plan.failure_reason;
  EXPECT_GE(plan.planning_time, 0.9 * o.time_budget);
  // Loose on purpose: it catches a search that runs on past its clock, not a loaded machine
  // (0.31 s for this 0.2 s budget in an ASan build with a compile running beside it).
  EXPECT_LT(plan.planning_time, 5 * o.time_budget) << "it must stop at its budget";
}

TEST_F(WallScene, AStartBoxedInFailsAfterItsSearchChecksTheSameWayOnEveryRun) {
  PlanarObstacles boxed = obstacles;
  boxed.add_ring({-2.0, -1.0}, 0.5, 0.1);
  const BaseValidity valid = [&](const Pose2& p) {
    return boxed.disc_free(p, kRadius + kResolution / 2);
  };
  PlanOptions o = options;
  o.time_budget = 60.0;  // far beyond what the checks take: the bound of work ends the search
  o.search_checks = 3000;
  const BasePlan first = plan_base_path(start, goal, bounds, valid, o);
  testing::expect_failed_on_search_checks(first, o.search_checks);
  EXPECT_LT(first.planning_time, 10.0);
  // A budget of work, so the failed query checks exactly as many states again.
  const BasePlan again = plan_base_path(start, goal, bounds, valid, o);
  EXPECT_EQ(again.states_checked, first.states_checked);
}

TEST_F(WallScene, ASearchChecksBoundLeavesAQueryThatNeedsFewerChecksAsItWas) {
  PlanOptions bounded = options;
  bounded.search_checks = 1'000'000;
  const BasePlan plain = plan_base_path(start, goal, bounds, validity(), options);
  const BasePlan with_bound = plan_base_path(start, goal, bounds, validity(), bounded);
  ASSERT_TRUE(plain.success) << plain.failure_reason;
  ASSERT_TRUE(with_bound.success) << with_bound.failure_reason;
  EXPECT_EQ(with_bound.path, plain.path);
  EXPECT_EQ(with_bound.states_checked, plain.states_checked);
}

TEST_F(WallScene, HeadingsOfExactlyPiAreAcceptedAtBothEnds) {
  // Pose2 headings are in (-π, π], OMPL's in [-π, π): π itself must be converted, not
  // rejected as out of bounds.
  const Pose2 from{-2.0, -1.0, M_PI}, to{2.0, -1.0, M_PI};
  const BasePlan plan = plan_base_path(from, to, bounds, validity(), options);
  ASSERT_TRUE(plan.success) << plan.failure_reason;
  EXPECT_EQ(plan.path.front(), from);
  EXPECT_EQ(plan.path.back(), to);
  for (const Pose2& p : plan.path) {
    EXPECT_GT(p.theta, -M_PI);
    EXPECT_LE(p.theta, M_PI);
  }
}

TEST_F(WallScene, StartInCollisionFailsWithoutPlanning) {
  const BasePlan plan = plan_base_path({0.0, 0.0, 0.0}, goal, bounds, validity(), options);
  EXPECT_EQ(plan.failure, PlanFailure::StartInvalid);
  EXPECT_EQ(plan.states_checked, 1u);
  EXPECT_NE(plan.failure_reason.find("in collision"), std::string::npos) << plan.failure_reason;
}

TEST_F(WallScene, GoalOutOfBoundsOrInCollisionFailsWithoutPlanning) {
  const BasePlan outside = plan_base_path(start, {4.0, 0.0, 0.0}, bounds, validity(), options);
  EXPECT_EQ(outside.failure, PlanFailure::GoalInvalid);
  EXPECT_NE(outside.failure_reason.find("out of bounds"), std::string::npos);
  const BasePlan blocked = plan_base_path(start, {0.0, 0.5, 0.0}, bounds, validity(), options);
  EXPECT_EQ(blocked.failure, PlanFailure::GoalInvalid);
  EXPECT_EQ(blocked.states_checked, 2u);
}

TEST_F(WallScene, UnusableRequestsAreRejected) {
  PlanOptions no_time = options;
  no_time.time_budget = 0.0;
  EXPECT_EQ(plan_base_path(start, goal, bounds, validity(), no_time).failure,
            PlanFailure::InvalidRequest);
  EXPECT_EQ(plan_base_path(start, goal, PlanarBounds{{1, 1}, {0, 0}}, validity(), options).failure,
            PlanFailure::InvalidRequest);
  EXPECT_EQ(plan_base_path(start, goal, bounds, BaseValidity{}, options).failure,
            PlanFailure::InvalidRequest);
}

TEST_F(WallScene, MovesNearAPointBehindTheWallFacingIt) {
  const BaseGoalRegion near{.center = {2.0, -2.0}, .radius = 0.8, .min_radius = 0.4};
  const BasePlan plan = plan_base_path_to_region(start, near, bounds, validity(), options);
  ASSERT_TRUE(plan.success) << plan.failure_reason;
  expect_same_pose(plan.path.front(), start);
  const Pose2& end = plan.path.back();
  EXPECT_TRUE(near.contains(end));
  const double d = std::hypot(end.x - 2.0, end.y + 2.0);
  EXPECT_GE(d, 0.4 - 1e-9);
  EXPECT_LE(d, 0.8 + 1e-9);
  const double facing = std::atan2(-2.0 - end.y, 2.0 - end.x);
  EXPECT_LE(std::abs(world::wrap_angle(end.theta - facing)), near.heading_tolerance + 1e-9);
  expect_path_free(plan);

  const BasePlan again = plan_base_path_to_region(start, near, bounds, validity(), options);
  EXPECT_EQ(plan.path, again.path);
}

TEST_F(WallScene, AlreadyInTheRegionIsATrivialPath) {
  const BaseGoalRegion near{.center = {-1.5, -1.0}, .radius = 0.8, .face_center = false};
  const BasePlan plan = plan_base_path_to_region(start, near, bounds, validity(), options);
  ASSERT_TRUE(plan.success);
  EXPECT_EQ(plan.path, std::vector<Pose2>{start});
}

TEST_F(WallScene, RegionWithNoFreePoseFailsAtOnce) {
  // Every pose within 0.3 m of a point in the middle of the wall is in collision.
  const BaseGoalRegion inside_wall{.center = {0.0, 0.0}, .radius = 0.3};
  const BasePlan plan = plan_base_path_to_region(start, inside_wall, bounds, validity(), options);
  EXPECT_EQ(plan.failure, PlanFailure::GoalInvalid);
  EXPECT_EQ(plan.states_checked, 1u + inside_wall.goal_checks);
  EXPECT_LT(plan.planning_time, options.time_budget / 2);
}

}  // namespace
}  // namespace pabt::planner
