// Forward kinematics against poses computed by hand from the URDF numbers.
//
// single_arm.urdf: shoulder yaw at (0.15, 0, 0.32) on the base, shoulder pitch 0.20 above it
// (so the shoulder is at height 0.52), upper arm 0.40, forearm 0.35, TCP 0.12 beyond the
// wrist. Pitch joints turn about +y, so a positive angle turns the arm downwards.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "test_scenes.hpp"
#include "world/robot_model.hpp"
#include "world/world_error.hpp"

namespace pabt::world {
namespace {

using std::numbers::pi;
using V = Eigen::Vector3d;

class Kinematics : public ::testing::Test {
 protected:
  RobotModel robot = RobotModel::load(testing::robot_urdf("single_arm.urdf"));
  Eigen::Isometry3d tcp(std::vector<double> q, Pose2 base = {}) {
    return robot.tcp_pose(0, q, base);
  }
};

#define EXPECT_VEC_NEAR(a, b) EXPECT_LT(((a) - (b)).norm(), 1e-9) << (a).transpose()

TEST_F(Kinematics, ZeroConfiguration_ArmStraightAheadAtShoulderHeight) {
  const Eigen::Isometry3d t = tcp({0, 0, 0, 0});
  EXPECT_VEC_NEAR(t.translation(), V(0.15 + 0.40 + 0.35 + 0.12, 0, 0.52));
  EXPECT_TRUE(t.linear().isApprox(Eigen::Matrix3d::Identity()));
}

TEST_F(Kinematics, ShoulderYaw_SwingsTheArmToTheLeft) {
  const Eigen::Isometry3d t = tcp({pi / 2, 0, 0, 0});
  EXPECT_VEC_NEAR(t.translation(), V(0.15, 0.87, 0.52));
  // The approach direction (TCP x) now points along world +y.
  EXPECT_VEC_NEAR(Eigen::Vector3d(t.linear().col(0)), V(0, 1, 0));
}

TEST_F(Kinematics, PositiveShoulderPitch_PointsTheArmDown) {
  const Eigen::Isometry3d t = tcp({0, pi / 2, 0, 0});
  EXPECT_VEC_NEAR(t.translation(), V(0.15, 0, 0.52 - 0.87));
  EXPECT_VEC_NEAR(Eigen::Vector3d(t.linear().col(0)), V(0, 0, -1));
}

TEST_F(Kinematics, ElbowAndWrist_FoldTheChain) {
  // Elbow down 90°: the forearm hangs from the elbow at (0.55, 0, 0.52).
  EXPECT_VEC_NEAR(tcp({0, 0, pi / 2, 0}).translation(), V(0.55, 0, 0.52 - 0.47));
  // Then the wrist back up 90°: the gripper points forward again from (0.55, 0, 0.17).
  EXPECT_VEC_NEAR(tcp({0, 0, pi / 2, -pi / 2}).translation(), V(0.67, 0, 0.17));
  // Shoulder up 45°, elbow down 90°: the elbow is 0.4·(cos 45°, sin 45°) from the shoulder
  // and the forearm points 45° down; the gripper goes on at 45° down (wrist 0) or straight
  // down (wrist +45°).
  const double c = std::sqrt(0.5);
  const V elbow(0.15 + 0.4 * c, 0, 0.52 + 0.4 * c);
  const V wrist = elbow + V(0.35 * c, 0, -0.35 * c);
  EXPECT_VEC_NEAR(tcp({0, -pi / 4, pi / 2, 0}).translation(), wrist + V(0.12 * c, 0, -0.12 * c));
  EXPECT_VEC_NEAR(tcp({0, -pi / 4, pi / 2, pi / 4}).translation(), wrist + V(0, 0, -0.12));
}

TEST_F(Kinematics, BasePose_MovesAndTurnsEverything) {
  const Eigen::Isometry3d t = tcp({0, 0, 0, 0}, {1.0, 2.0, pi / 2});
  EXPECT_VEC_NEAR(t.translation(), V(1.0, 2.0 + 1.02, 0.52));
  const Eigen::Isometry3d u = tcp({-pi / 2, 0, 0, 0}, {1.0, 2.0, pi / 2});
  EXPECT_VEC_NEAR(u.translation(), V(1.0 + 0.87, 2.0 + 0.15, 0.52));
}

TEST_F(Kinematics, LinkPoses_AreTheJointFramesAlongTheChain) {
  const ArmFk f = robot.fk("arm", std::vector<double>{0, 0, 0, 0}, Pose2{});
  ASSERT_EQ(f.link_poses.size(), 5u);  // turret, upper arm, forearm, gripper, tcp
  EXPECT_VEC_NEAR(f.link_poses[0].translation(), V(0.15, 0, 0.32));
  EXPECT_VEC_NEAR(f.link_poses[1].translation(), V(0.15, 0, 0.52));
  EXPECT_VEC_NEAR(f.link_poses[2].translation(), V(0.55, 0, 0.52));
  EXPECT_VEC_NEAR(f.link_poses[3].translation(), V(0.90, 0, 0.52));
  EXPECT_VEC_NEAR(f.link_poses[4].translation(), V(1.02, 0, 0.52));
  EXPECT_TRUE(f.tcp.isApprox(f.link_poses[4]));
}

TEST_F(Kinematics, AllEntryPointsAgree) {
  // fk, tcp_pose and fk_all compute the same poses for arbitrary configurations.
  const Pose2 base{0.3, -0.7, 2.1};
  ArmFk f;
  std::vector<Eigen::Isometry3d> all;
  for (int k = 0; k < 20; ++k) {
    const std::vector<double> q{std::sin(k * 1.3) * 2.5, std::cos(k * 0.7) * 1.5,
                                std::sin(k * 2.1) * 2.4, std::cos(k * 1.9) * 1.8};
    robot.fk(0, q, base, f);
    robot.fk_all(base, {q}, all);
    EXPECT_TRUE(f.tcp.isApprox(robot.tcp_pose(0, q, base), 1e-12));
    for (std::size_t s = 0; s < f.link_poses.size(); ++s)
      EXPECT_TRUE(f.link_poses[s].isApprox(all[robot.arm(0).links[s]], 1e-12));
    EXPECT_TRUE(all[0].isApprox(base.to_isometry()));
  }
}

TEST_F(Kinematics, JacobianMatchesFiniteDifferences) {
  const Pose2 base{0.5, 0.2, 0.4};
  const std::vector<double> q{0.3, -0.4, 1.1, 0.5};
  const auto j = robot.tcp_jacobian(0, q, base);
  const double h = 1e-6;
  for (int c = 0; c < 4; ++c) {
    std::vector<double> qp = q, qm = q;
    qp[c] += h;
    qm[c] -= h;
    const V dp = (tcp(qp, base).translation() - tcp(qm, base).translation()) / (2 * h);
    EXPECT_LT((dp - j.col(c).head<3>()).norm(), 1e-6) << "column " << c;
    const Eigen::AngleAxisd dr(tcp(qp, base).linear() * tcp(qm, base).linear().transpose());
    EXPECT_LT((dr.axis() * dr.angle() / (2 * h) - j.col(c).tail<3>()).norm(), 1e-5);
  }
}

TEST_F(Kinematics, Workspace_IsTheBallAroundTheShoulderPitchThatHoldsEveryTcp) {
  // The yaw joint turns about the vertical through the pitch joint above it, so the ball is
  // centred on the pitch joint, and its radius is the chain beyond: 0.40 + 0.35 + 0.12.
  EXPECT_NEAR(robot.arm(0).workspace_radius, 0.87, 1e-12);
  const Pose2 base{1.0, 2.0, pi / 2};
  EXPECT_VEC_NEAR(robot.workspace_centre(0, base), V(1.0, 2.15, 0.52));
  // Stretched straight up, the TCP is on the ball's surface: the bound is tight.
  EXPECT_NEAR(
      (tcp({0.7, -pi / 2, 0, 0}, base).translation() - robot.workspace_centre(0, base)).norm(),
      robot.arm(0).workspace_radius, 1e-9);
  for (int k = 0; k < 50; ++k) {
    const std::vector<double> q{std::sin(k * 1.3) * 2.5, std::cos(k * 0.7) * 1.5,
                                std::sin(k * 2.1) * 2.4, std::cos(k * 1.9) * 1.8};
    EXPECT_LE((tcp(q, base).translation() - robot.workspace_centre(0, base)).norm(),
              robot.arm(0).workspace_radius + 1e-9);
  }
  // Each arm of the dual-arm robot has its own ball, at its own shoulder.
  const RobotModel dual = RobotModel::load(testing::robot_urdf("dual_arm.urdf"));
  EXPECT_VEC_NEAR(dual.workspace_centre(0, {}), V(0.12, 0.16, 0.52));
  EXPECT_VEC_NEAR(dual.workspace_centre(1, {}), V(0.12, -0.16, 0.52));
}

TEST_F(Kinematics, DualArm_ArmsMirrorEachOther) {
  const RobotModel dual = RobotModel::load(testing::robot_urdf("dual_arm.urdf"));
  const std::vector<double> zero{0, 0, 0, 0};
  EXPECT_VEC_NEAR(dual.tcp_pose(0, zero, {}).translation(), V(0.12 + 0.87, 0.16, 0.52));
  EXPECT_VEC_NEAR(dual.tcp_pose(1, zero, {}).translation(), V(0.12 + 0.87, -0.16, 0.52));
  EXPECT_VEC_NEAR(dual.tcp_pose(0, std::vector<double>{-pi / 2, 0, 0, 0}, {}).translation(),
                  V(0.12, 0.16 - 0.87, 0.52));
}

TEST_F(Kinematics, WrongNumberOfJointValuesIsAnError) {
  EXPECT_THROW(robot.tcp_pose(0, std::vector<double>{0, 0, 0}, {}), WorldError);
  ArmFk f;
  EXPECT_THROW(robot.fk(0, std::vector<double>{0, 0, 0, 0, 0}, {}, f), WorldError);
}

TEST_F(Kinematics, ClampAndLimits) {
  EXPECT_EQ(robot.clamp(0, std::vector<double>{5, -5, 0, 0}),
            (std::vector<double>{2.9, -2.2, 0, 0}));
  EXPECT_TRUE(robot.within_limits(0, std::vector<double>{2.9, -2.2, 0, 0}));
  EXPECT_FALSE(robot.within_limits(0, std::vector<double>{3.0, 0, 0, 0}));
  EXPECT_FALSE(robot.within_limits(0, std::vector<double>{0, 0, 0}));
}

}  // namespace
}  // namespace pabt::world
