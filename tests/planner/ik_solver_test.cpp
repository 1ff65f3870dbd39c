// Inverse kinematics over a forward-kinematics callback: targets made by the FK of random
// joint values (so all are reachable) are reached within tolerance, with and without an
// approach axis or a full orientation, inside the joint limits, by finite differences and
// through a Jacobian callback, also with a prismatic lift (metres) under the arm; unreachable
// targets fail cleanly; answers repeat. The 7-DOF URDF arm: seven_dof_ik_test.cpp.

#include <gtest/gtest.h>

#include <random>

#include "four_dof_arm.hpp"
#include "planner/motion/ik_solver.hpp"
#include "planner/sampling/random.hpp"

namespace pabt::planner {
namespace {

using Q = std::vector<double>;

struct FourDofIk : ::testing::Test {
  testing::FourDofArm arm;
  JointLimits limits = arm.limits();
  ForwardKinematics fk = [this](std::span<const double> q) { return arm.fk(q); };

  Q random_q(std::mt19937_64& rng) const {
    Q q(limits.size());
    for (std::size_t i = 0; i < q.size(); ++i)
      q[i] = uniform(rng, limits.lower[i], limits.upper[i]);
    return q;
  }
  static double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
  }
  /// Of `n` seeded targets with their approach axes, made by the FK of joint values anywhere
  /// in the limits, how many `solve_ik` reaches (with `jacobian`, or finite differences when
  /// it is empty); each answer is checked here.
  int reached_over_the_whole_joint_space(int n, const TcpJacobian& jacobian) {
    std::mt19937_64 rng(12);
    int reached = 0;
    for (int i = 0; i < n; ++i) {
      const Eigen::Isometry3d goal = arm.fk(random_q(rng));
      const IkTarget target{.position = goal.translation(), .approach_axis = goal.linear().col(2)};
      const IkOptions options{.rng_seed = static_cast<std::uint64_t>(i)};
      const IkResult r = jacobian ? solve_ik(fk, jacobian, limits, target, options)
                                  : solve_ik(fk, limits, target, options);
      if (!r.success) continue;
      ++reached;
      EXPECT_TRUE(limits.contains(r.q));
      const Eigen::Isometry3d at = arm.fk(r.q);
      EXPECT_LE((at.translation() - target.position).norm(), target.position_tolerance);
      EXPECT_LE(angle_between(at.linear().col(2), *target.approach_axis), target.angle_tolerance);
    }
    return reached;
  }
};

TEST_F(FourDofIk, ReachesEveryTargetInTheWorkingRangeWithItsApproachAxis) {
  // Targets at least 0.3 m from the shoulder: where the arm works (objects on tables).
  std::mt19937_64 rng(11);
  const Eigen::Vector3d shoulder(0.0, 0.0, arm.shoulder_height);
  int tested = 0;
  while (tested < 200) {
    const Eigen::Isometry3d goal = arm.fk(random_q(rng));
    if ((goal.translation() - shoulder).norm() < 0.3) continue;
    ++tested;
    const IkTarget target{.position = goal.translation(), .approach_axis = goal.linear().col(2)};
    const IkResult r =
        solve_ik(fk, limits, target, {.rng_seed = static_cast<std::uint64_t>(tested)});
    ASSERT_TRUE(r.success) << "target " << tested << ": " << r.failure_reason;
    ASSERT_TRUE(limits.contains(r.q));
    const Eigen::Isometry3d reached = arm.fk(r.q);  // checked here, not trusted from the solver
    EXPECT_LE((reached.translation() - target.position).norm(), target.position_tolerance);
    EXPECT_LE(angle_between(reached.linear().col(2), *target.approach_axis),
              target.angle_tolerance);
    EXPECT_NEAR(r.position_error, (reached.translation() - target.position).norm(), 1e-12);
  }
}

TEST_F(FourDofIk, ReachesNearlyAllTargetsOfTheWholeJointSpace) {
  // Random joint values anywhere in the limits, so also targets with the arm folded back
  // against its shoulder, whose few solutions lie next to the limits: a local solver with
  // random restarts misses a small share of those (docs/motion.md).
  const int n = 1000;
  EXPECT_GE(reached_over_the_whole_joint_space(n, TcpJacobian{}), 0.99 * n);
}

TEST_F(FourDofIk, ReachesPositionsAloneFromTheCurrentConfiguration) {
  std::mt19937_64 rng(13);
  for (int i = 0; i < 100; ++i) {
    const Q current = random_q(rng);
    const IkTarget target{.position = arm.fk(random_q(rng)).translation()};
    const IkResult r = solve_ik(fk, limits, target, {.seed = current});
    ASSERT_TRUE(r.success) << r.failure_reason;
    EXPECT_LE((arm.fk(r.q).translation() - target.position).norm(), target.position_tolerance);
  }
}

TEST_F(FourDofIk, TopDownGraspPointsTheTcpDown) {
  const IkTarget target{.position = {0.45, 0.2, 0.05}, .approach_axis = Eigen::Vector3d(0, 0, -1)};
  const IkResult r = solve_ik(fk, limits, target);
  ASSERT_TRUE(r.success) << r.failure_reason;
  const Eigen::Isometry3d tcp = arm.fk(r.q);
  EXPECT_LE(angle_between(tcp.linear().col(2), -Eigen::Vector3d::UnitZ()), target.angle_tolerance);
  EXPECT_NEAR(r.q[1] + r.q[2] + r.q[3], M_PI / 2, 2 * target.angle_tolerance);
}

TEST_F(FourDofIk, NarrowLimitsAreRespected) {
  // The elbow may only bend one way and not far: solutions with the other elbow are out.
  JointLimits narrow = limits;
  narrow.lower[2] = 0.2;
  narrow.upper[2] = 1.0;
  std::mt19937_64 rng(14);
  int solved = 0;
  for (int i = 0; i < 50; ++i) {
    Q q = random_q(rng);
    narrow.clamp(q);
    const IkTarget target{.position = arm.fk(q).translation()};
    const IkResult r = solve_ik(fk, narrow, target, {.seed = Q{0.0, 0.0, 0.0, 0.0}});
    ASSERT_TRUE(r.success) << r.failure_reason;
    EXPECT_TRUE(narrow.contains(r.q));
    EXPECT_GE(r.q[2], 0.2);
    EXPECT_LE(r.q[2], 1.0);
    ++solved;
  }
  EXPECT_EQ(solved, 50);
}

TEST_F(FourDofIk, UnreachableTargetFailsCleanlyAfterEveryAttempt) {
  const IkTarget far{.position = {2.0, 0.0, 0.3}};  // reach is 0.72 m from the shoulder
  const IkOptions options{.max_restarts = 5};
  const IkResult r = solve_ik(fk, limits, far, options);
  EXPECT_FALSE(r.success);
  EXPECT_TRUE(r.q.empty());
  EXPECT_EQ(r.attempts, options.max_restarts + 1);
  EXPECT_NEAR(r.position_error, 2.0 - 0.72, 1e-3) << "the closest is the arm stretched out";
  EXPECT_NE(r.failure_reason.find("no IK solution"), std::string::npos) << r.failure_reason;

  // Reachable position, impossible approach: this arm's hand cannot point sideways off its
  // yaw plane (along y while the target lies on the x axis).
  const IkTarget twisted{.position = {0.5, 0.0, 0.3}, .approach_axis = Eigen::Vector3d(0, 1, 0)};
  const IkResult t = solve_ik(fk, limits, twisted, options);
  EXPECT_FALSE(t.success);
  EXPECT_NE(t.failure_reason.find("approach axis"), std::string::npos) << t.failure_reason;
}

TEST_F(FourDofIk, SameInputsGiveTheSameAnswer) {
  const IkTarget target{.position = {0.3, -0.3, 0.2}, .approach_axis = Eigen::Vector3d(0, 0, -1)};
  const IkOptions options{.seed = Q{2.0, -1.0, 1.0, 0.0}, .rng_seed = 5};
  const IkResult a = solve_ik(fk, limits, target, options);
  const IkResult b = solve_ik(fk, limits, target, options);
  ASSERT_TRUE(a.success);
  EXPECT_EQ(a.q, b.q);
  EXPECT_EQ(a.iterations, b.iterations);
}

TEST_F(FourDofIk, TheAnalyticJacobianReachesTheTargetsTheFiniteDifferencesReach) {
  const TcpJacobian jacobian = [this](std::span<const double> q) { return arm.jacobian(q); };
  const int n = 1000;
  EXPECT_GE(reached_over_the_whole_joint_space(n, jacobian), 0.99 * n);
}

TEST_F(FourDofIk, AWrongJacobianFailsInsteadOfAnsweringWrongly) {
  // Every answer is checked against the FK: a Jacobian of the wrong sign cannot descend.
  const TcpJacobian wrong = [this](std::span<const double> q) {
    Eigen::Matrix<double, 6, Eigen::Dynamic> j = arm.jacobian(q);
    j *= -1.0;
    return j;
  };
  const IkTarget target{.position = {0.45, 0.2, 0.05}, .approach_axis = Eigen::Vector3d(0, 0, -1)};
  const IkResult r = solve_ik(fk, wrong, limits, target, {.max_restarts = 3});
  EXPECT_FALSE(r.success);
  EXPECT_TRUE(r.q.empty());
}

TEST_F(FourDofIk, AFullOrientationIsReachedWhenTheArmCanTakeIt) {
  // A 4-DOF arm takes only the orientations of its own configurations: those of FK targets.
  const TcpJacobian jacobian = [this](std::span<const double> q) { return arm.jacobian(q); };
  std::mt19937_64 rng(15);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Isometry3d goal = arm.fk(random_q(rng));
    const IkTarget target{.position = goal.translation(), .orientation = goal.linear()};
    for (const bool analytic : {false, true}) {
      const IkResult r = analytic ? solve_ik(fk, jacobian, limits, target, {.rng_seed = 1})
                                  : solve_ik(fk, limits, target, {.rng_seed = 1});
      if (!r.success) continue;  // the whole joint space: a few misses, as above
      const Eigen::Isometry3d at = arm.fk(r.q);
      EXPECT_LE(Eigen::AngleAxisd(at.linear() * goal.linear().transpose()).angle(),
                target.angle_tolerance);
    }
  }
  const IkTarget both{.approach_axis = Eigen::Vector3d::UnitZ(),
                      .orientation = Eigen::Matrix3d::Identity()};
  EXPECT_NE(solve_ik(fk, limits, both).failure_reason.find("not both"), std::string::npos);
  const IkTarget skewed{.orientation = 2.0 * Eigen::Matrix3d::Identity()};
  EXPECT_NE(solve_ik(fk, limits, skewed).failure_reason.find("rotation"), std::string::npos);
}

// A prismatic lift under the arm (a torso): its limits and steps are in metres, the others
// in radians, and the solver mixes them without treating either as the other.
TEST_F(FourDofIk, APrismaticLiftInMetresIsSolvedWithTheArm) {
  const JointLimits lifted{{0.0, -M_PI, -1.6, -2.5, -2.0}, {0.5, M_PI, 1.6, 2.5, 2.0}};
  const auto arm_q = [](std::span<const double> q) { return q.subspan(1); };
  const ForwardKinematics lift_fk = [&](std::span<const double> q) {
    return Eigen::Translation3d(0, 0, q[0]) * arm.fk(arm_q(q));
  };
  const TcpJacobian lift_jacobian = [&](std::span<const double> q) {
    Eigen::Matrix<double, 6, Eigen::Dynamic> j(6, 5);
    j.col(0) << Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero();  // m/s per m/s of lift
    j.rightCols(4) = arm.jacobian(arm_q(q));
    return j;
  };
  std::mt19937_64 rng(16);
  int reached = 0;
  const int n = 300;
  for (int i = 0; i < n; ++i) {
    Q q(5);
    for (std::size_t k = 0; k < q.size(); ++k)
      q[k] = uniform(rng, lifted.lower[k], lifted.upper[k]);
    const Eigen::Isometry3d goal = lift_fk(q);
    const IkTarget target{.position = goal.translation(), .approach_axis = goal.linear().col(2)};
    const IkOptions options{.rng_seed = static_cast<std::uint64_t>(i)};
    const IkResult r = solve_ik(lift_fk, lift_jacobian, lifted, target, options);
    if (!r.success) continue;
    ++reached;
    ASSERT_TRUE(lifted.contains(r.q));
    EXPECT_LE((lift_fk(r.q).translation() - target.position).norm(), target.position_tolerance);
  }
  EXPECT_GE(reached, 0.99 * n);
  // Above the arm's reach without the lift (shoulder 0.30 m, links 0.72 m): the lift must rise.
  const IkTarget high{.position = {0.2, 0.0, 1.25}};
  for (const bool analytic : {false, true}) {
    const IkResult r =
        analytic ? solve_ik(lift_fk, lift_jacobian, lifted, high) : solve_ik(lift_fk, lifted, high);
    ASSERT_TRUE(r.success) << r.failure_reason;
    EXPECT_GT(r.q[0], 0.2);
    EXPECT_LE(r.q[0], 0.5);
  }
}

// A continuous joint (a wrist roll) seeded at π whose target lies just past π, at -3.0 rad: the
// shorter way is on round through ±π. Its range [-π, π] is no limit: the solver must not hold
// it at π as it holds a bounded joint at its limit (it did, and failed with no restarts left).
TEST(WrappingJointIk, TurnsOnThroughPiInsteadOfStoppingThere) {
  const ForwardKinematics roll = [](std::span<const double> q) {
    // A 0.3 m arm turned about z by the roll, 0.2 m along a bounded prismatic joint's x.
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = Eigen::Vector3d(q[1], 0.0, 0.0);
    t.rotate(Eigen::AngleAxisd(q[0], Eigen::Vector3d::UnitZ()));
    t.translate(Eigen::Vector3d(0.3, 0.0, 0.0));
    return t;
  };
  const JointLimits limits{{-M_PI, 0.0}, {M_PI, 0.5}, {1, 0}};
  const Q goal_q{-3.0, 0.2};
  const Eigen::Isometry3d goal = roll(goal_q);
  const IkTarget target{.position = goal.translation(),
                        .orientation = Eigen::Matrix3d(goal.linear())};
  for (const double seed : {M_PI, -M_PI}) {
    const IkOptions options{.seed = {seed, 0.2}, .max_restarts = 0};
    const IkResult r = solve_ik(roll, limits, target, options);
    ASSERT_TRUE(r.success) << "seed " << seed << ": " << r.failure_reason;
    EXPECT_NEAR(r.q[0], -3.0, 1e-3);
    EXPECT_TRUE(limits.contains(r.q));
    EXPECT_EQ(r.attempts, 1);
  }
}

TEST_F(FourDofIk, BadRequestsFailWithTheirReason) {
  EXPECT_FALSE(solve_ik(fk, limits, {}, {.seed = Q{0.0}}).success);
  EXPECT_FALSE(solve_ik(fk, JointLimits{}, {}).success);
  EXPECT_FALSE(solve_ik(ForwardKinematics{}, limits, {}).success);
  const IkResult zero_axis = solve_ik(fk, limits, {.approach_axis = Eigen::Vector3d::Zero()});
  EXPECT_FALSE(zero_axis.success);
  EXPECT_FALSE(zero_axis.failure_reason.empty());
}

}  // namespace
}  // namespace pabt::planner
