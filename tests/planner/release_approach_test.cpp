// The release approach puts a held object down upright: a top-down grasp comes down again, a
// side grasp comes in level from the arm's shoulder, a gripper left pointing up never asks for
// an approach from below, and an object carried tipped over is put down on the face it rests
// on in the gripper.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "planner/sampling/release_approach.hpp"

namespace pabt::planner {
namespace {

// A TCP frame (z along the approach) at `at` whose approach axis is `approach` (unit).
Eigen::Isometry3d tcp_along(const Eigen::Vector3d& at, const Eigen::Vector3d& approach) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), approach).toRotationMatrix();
  t.translation() = at;
  return t;
}

Eigen::Isometry3d upright_at(const Eigen::Vector3d& at) {
  Eigen::Isometry3d o = Eigen::Isometry3d::Identity();
  o.translation() = at;
  return o;
}

TEST(ReleaseApproach, ATopDownGraspComesDownAgainWithTheObjectWhereTheGripperHoldsIt) {
  ReleaseGeometry g;
  g.tcp = tcp_along({0.5, 0.0, 0.9}, -Eigen::Vector3d::UnitZ());
  g.object = upright_at({0.5, 0.0, 0.87});  // 3 cm below the TCP, along its approach
  g.shoulder = {0.1, 0.0};
  g.centre = {0.6, 0.2, 0.78};
  const ReleaseApproach a = release_approach(g);
  EXPECT_NEAR(a.approach.z(), -1.0, 1e-9);
  EXPECT_NEAR(a.approach.head<2>().norm(), 0.0, 1e-6);
  EXPECT_NEAR(a.along, 0.03, 1e-9);
  EXPECT_FALSE(a.gripper_points_up);
}

TEST(ReleaseApproach, ASideGraspComesInLevelFromTheShoulderNotFromTheBaseCentre) {
  ReleaseGeometry g;
  g.tcp = tcp_along({0.5, 0.0, 0.9}, Eigen::Vector3d::UnitX());
  g.object = upright_at({0.54, 0.0, 0.9});
  g.shoulder = {0.0, 0.2};  // offset from the base's centre line
  g.centre = {1.0, 0.2, 0.8};
  g.base_heading = 0.7;  // not used: the centre is away from the shoulder
  const ReleaseApproach a = release_approach(g);
  EXPECT_NEAR(a.approach.z(), 0.0, 1e-9);
  EXPECT_NEAR(a.approach.x(), 1.0, 1e-9);  // along the shoulder → centre line, y = 0.2 both
  EXPECT_NEAR(a.approach.y(), 0.0, 1e-9);
  EXPECT_NEAR(a.along, 0.04, 1e-9);
  EXPECT_NEAR(a.approach.norm(), 1.0, 1e-12);
}

TEST(ReleaseApproach, AboveTheShoulderTheBaseHeadingGivesTheLevelDirection) {
  ReleaseGeometry g;
  g.tcp = tcp_along({0.3, 0.0, 0.9}, Eigen::Vector3d::UnitX());
  g.object = upright_at({0.34, 0.0, 0.9});
  g.shoulder = {0.3, 0.0};
  g.centre = {0.3, 0.0, 0.6};
  g.base_heading = std::numbers::pi / 2;
  const ReleaseApproach a = release_approach(g);
  EXPECT_NEAR(a.approach.x(), 0.0, 1e-9);
  EXPECT_NEAR(a.approach.y(), 1.0, 1e-9);
}

TEST(ReleaseApproach, AGripperLeftPointingUpNeverAsksToComeFromBelow) {
  ReleaseGeometry g;
  // Raised 60° above level by a motion stopped short, holding a box by its side.
  const Eigen::Vector3d up_tilted(std::cos(std::numbers::pi / 3), 0.0,
                                  std::sin(std::numbers::pi / 3));
  g.tcp = tcp_along({0.5, 0.0, 1.0}, up_tilted);
  g.object = upright_at({0.5, 0.0, 1.0});
  g.object.translation() += 0.04 * up_tilted;
  g.shoulder = {0.0, 0.0};
  g.centre = {0.8, 0.0, 0.8};
  const ReleaseApproach a = release_approach(g);
  EXPECT_TRUE(a.gripper_points_up);
  EXPECT_LE(a.approach.z(), 1e-9);
  EXPECT_NEAR(a.approach.norm(), 1.0, 1e-12);
}

TEST(ReleaseApproach, AnObjectCarriedTippedOverIsPutDownOnTheFaceItRestsOnNow) {
  ReleaseGeometry g;
  g.tcp = tcp_along({0.5, 0.0, 0.9}, -Eigen::Vector3d::UnitZ());
  // The box lies on its side in the gripper: its own x axis points up now. A top-down grasp
  // of it still comes down, since the axis that is up stays up.
  g.object = upright_at({0.5, 0.0, 0.87});
  g.object.linear() =
      Eigen::AngleAxisd(-std::numbers::pi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  g.shoulder = {0.1, 0.0};
  g.centre = {0.6, 0.0, 0.78};
  const ReleaseApproach a = release_approach(g);
  EXPECT_NEAR(a.approach.z(), -1.0, 1e-9);
  EXPECT_FALSE(a.gripper_points_up);
}

TEST(ReleaseApproach, ARollingObjectHeldUpsideDownPutsItsOwnAxisUp) {
  ReleaseGeometry g;
  // The gripper points straight up, holding a cylinder whose axis lies along the gripper's x:
  // only the cylinder's own axis may go up, and the approach that does so is level.
  g.tcp = tcp_along({0.5, 0.0, 0.9}, Eigen::Vector3d::UnitZ());
  g.object = g.tcp;
  g.object.linear() =
      g.tcp.linear() *
      Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  g.rolls_when_lying = true;
  g.shoulder = {0.0, 0.0};
  g.centre = {0.8, 0.0, 0.8};
  const ReleaseApproach a = release_approach(g);
  EXPECT_TRUE(a.gripper_points_up);
  EXPECT_NEAR(a.approach.z(), 0.0, 1e-9);
  EXPECT_NEAR(a.approach.x(), 1.0, 1e-9);
  // Not rolling, the axis most nearly along the approach goes up: the gripper comes down.
  g.rolls_when_lying = false;
  EXPECT_NEAR(release_approach(g).approach.z(), -1.0, 1e-9);
}

}  // namespace
}  // namespace pabt::planner
