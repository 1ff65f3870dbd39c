// Base poses from which the arm reaches a target on a table, HBF style: every sample is in
// the annulus, faces the target, is free, and its joint values really reach the target (by
// the test's own FK); same seed, same samples; an unreachable target fails with its reason.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "four_dof_arm.hpp"
#include "planar_obstacles.hpp"
#include "planner/motion/ik_solver.hpp"
#include "planner/sampling/base_pose_sampler.hpp"

namespace pabt::planner {
namespace {

using testing::PlanarObstacles;
using testing::Rect;
using world::Pose2;

constexpr double kBaseRadius = 0.25;
constexpr double kArmMountHeight = 0.40;  // the arm's base frame above the floor

// A table (1 m × 0.6 m footprint, top at 0.75 m) and a wall behind it; the arm sits at the
// base's centre.
struct TableScene : ::testing::Test {
  testing::FourDofArm arm;
  JointLimits limits = arm.limits();
  PlanarObstacles obstacles{{Rect{{1.5, -0.3}, {2.5, 0.3}}, Rect{{1.0, 1.0}, {3.0, 1.2}}}};
  Eigen::Vector3d target{1.6, 0.0, 0.80};  // an object near the table's near edge
  const IkTarget ik_target_template{.approach_axis = Eigen::Vector3d(0, 0, -1)};

  static Eigen::Isometry3d arm_base(const Pose2& base) { return base.to_isometry(kArmMountHeight); }
  BaseValidity base_free() const {
    return [this](const Pose2& p) { return obstacles.disc_free(p, kBaseRadius); };
  }
  // Top-down IK in the arm's frame: what the planner will wire from the world's FK.
  ReachIk reach() const {
    return
        [this](const Pose2& base, const Eigen::Vector3d& t) -> std::optional<std::vector<double>> {
          IkTarget local = ik_target_template;
          local.position = arm_base(base).inverse() * t;
          const IkResult r = solve_ik([this](std::span<const double> q) { return arm.fk(q); },
                                      limits, local, {.max_restarts = 4});
          if (!r.success) return std::nullopt;
          return r.q;
        };
  }
};

TEST_F(TableScene, SamplesAreFreeFacingInTheAnnulusAndReachTheTarget) {
  std::mt19937_64 rng(21);
  const BasePoseOptions options{
      .min_radius = 0.35, .max_radius = 0.75, .count = 10, .max_tries = 400};
  const Samples<BasePoseSample> s = sample_base_poses(target, base_free(), reach(), rng, options);
  ASSERT_EQ(s.values.size(), 10u) << s.failure_reason;
  EXPECT_GT(s.tries, 10u) << "the table should rule out some of the annulus";
  for (const BasePoseSample& sample : s.values) {
    const Pose2& b = sample.base;
    EXPECT_TRUE(obstacles.disc_free(b, kBaseRadius));
    const double d = std::hypot(target.x() - b.x, target.y() - b.y);
    EXPECT_GE(d, options.min_radius - 1e-12);
    EXPECT_LE(d, options.max_radius + 1e-12);
    const double facing = std::atan2(target.y() - b.y, target.x() - b.x);
    EXPECT_NEAR(world::wrap_angle(b.theta - facing), 0.0, 1e-9);
    ASSERT_TRUE(limits.contains(sample.q));
    const Eigen::Isometry3d tcp = arm_base(b) * arm.fk(sample.q);
    EXPECT_LE((tcp.translation() - target).norm(), ik_target_template.position_tolerance);
    EXPECT_LE(tcp.linear().col(2).z(), -std::cos(ik_target_template.angle_tolerance) + 1e-12)
        << "top-down";
  }
}

TEST_F(TableScene, SameSeedGivesTheSameSamples) {
  auto draw = [&](std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    return sample_base_poses(target, base_free(), reach(), rng, {.count = 5, .max_tries = 200});
  };
  const auto a = draw(5), b = draw(5), c = draw(6);
  ASSERT_EQ(a.values.size(), 5u);
  EXPECT_EQ(a.tries, b.tries);
  for (std::size_t i = 0; i < a.values.size(); ++i) {
    EXPECT_EQ(a.values[i].base, b.values[i].base);
    EXPECT_EQ(a.values[i].q, b.values[i].q);
  }
  EXPECT_NE(a.values[0].base, c.values[0].base);
}

TEST_F(TableScene, RanksSamplesByDistanceFromTheRobot) {
  std::mt19937_64 rng(7);
  const Pose2 robot{0.0, 0.0, 0.0};
  const auto s = sample_base_poses(target, base_free(), reach(), rng,
                                   {.prefer_near = robot, .count = 6, .max_tries = 300});
  ASSERT_EQ(s.values.size(), 6u);
  for (std::size_t i = 0; i + 1 < s.values.size(); ++i) {
    EXPECT_LE(world::planar_distance(s.values[i].base, robot),
              world::planar_distance(s.values[i + 1].base, robot));
  }
}

// With a near-side share of 1, every try draws a direction within 90 degrees of the one from
// the target to the robot: the robot, below the table, gets poses on its own side of the
// target only (a drive to the far side would pass it), where without the share some come from
// above it.
TEST_F(TableScene, ANearSideShareDrawsPosesOnTheRobotsSideOfTheTarget) {
  const Pose2 robot{1.6, -3.0, 0.0};
  const auto far_side = [&](const BasePoseSample& s) { return s.base.y > target.y(); };
  std::mt19937_64 rng(11);
  const auto near = sample_base_poses(
      target, base_free(), reach(), rng,
      {.prefer_near = robot, .near_side_share = 1.0, .count = 8, .max_tries = 400});
  ASSERT_EQ(near.values.size(), 8u) << near.failure_reason;
  for (const auto& sample : near.values)
    EXPECT_FALSE(far_side(sample)) << "(" << sample.base.x << ", " << sample.base.y << ")";
  std::mt19937_64 same_rng(11);
  const auto anywhere = sample_base_poses(target, base_free(), reach(), same_rng,
                                          {.prefer_near = robot, .count = 8, .max_tries = 400});
  ASSERT_EQ(anywhere.values.size(), 8u) << anywhere.failure_reason;
  EXPECT_TRUE(std::any_of(anywhere.values.begin(), anywhere.values.end(), far_side));
}

TEST_F(TableScene, OutOfBoundsAndJitterAreHonoured) {
  std::mt19937_64 rng(8);
  const PlanarBounds bounds{{0.0, -2.0}, {1.55, 2.0}};  // only the near side of the table
  const auto s =
      sample_base_poses(target, base_free(), reach(), rng,
                        {.heading_jitter = 0.2, .bounds = bounds, .count = 5, .max_tries = 400});
  ASSERT_EQ(s.values.size(), 5u) << s.failure_reason;
  for (const auto& sample : s.values) {
    EXPECT_TRUE(bounds.contains(sample.base));
    const double facing = std::atan2(target.y() - sample.base.y, target.x() - sample.base.x);
    EXPECT_LE(std::abs(world::wrap_angle(sample.base.theta - facing)), 0.2 + 1e-12);
  }
}

TEST_F(TableScene, UnreachableTargetFailsAfterMaxTriesWithItsReason) {
  std::mt19937_64 rng(9);
  const Eigen::Vector3d high{1.6, 0.0, 2.5};  // above the arm's reach from any base pose
  const auto s = sample_base_poses(high, base_free(), reach(), rng, {.max_tries = 30});
  EXPECT_FALSE(s.found());
  EXPECT_EQ(s.tries, 30u);
  EXPECT_NE(s.failure_reason.find("out of the arm's reach"), std::string::npos) << s.failure_reason;
}

}  // namespace
}  // namespace pabt::planner
