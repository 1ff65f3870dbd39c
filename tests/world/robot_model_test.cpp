// Loading robots from URDF: the shipped robots' structure, and clear errors for bad files.

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_scenes.hpp"
#include "world/robot_model.hpp"
#include "world/simulation.hpp"
#include "world/world_error.hpp"

namespace pabt::world {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using testing::robot_urdf;
using testing::test_data;
using ::testing::ThrowsMessage;

std::vector<std::string> joint_names(const ArmModel& arm) {
  std::vector<std::string> out;
  for (const JointModel& j : arm.joints)
    out.push_back(j.name);
  return out;
}

std::vector<std::string> link_names(const RobotModel& robot, const ArmModel& arm) {
  std::vector<std::string> out;
  for (int l : arm.links)
    out.push_back(robot.link(l).name);
  return out;
}

TEST(RobotModel, SingleArm_HasOneFourJointArmWithLimitsAndTcp) {
  const RobotModel robot = RobotModel::load(robot_urdf("single_arm.urdf"));
  EXPECT_EQ(robot.name(), "single_arm");
  EXPECT_EQ(robot.links().size(), 6u);
  EXPECT_EQ(robot.link(0).name, "base_link");
  ASSERT_EQ(robot.arms().size(), 1u);
  const ArmModel& arm = robot.arm(0);
  EXPECT_EQ(arm.name, "arm");
  EXPECT_THAT(joint_names(arm), ElementsAre("arm_shoulder_yaw", "arm_shoulder_pitch",
                                            "arm_elbow_pitch", "arm_wrist_pitch"));
  EXPECT_THAT(link_names(robot, arm),
              ElementsAre("arm_turret", "arm_upper_arm", "arm_forearm", "arm_gripper", "arm_tcp"));
  EXPECT_EQ(robot.link(arm.gripper_link).name, "arm_gripper");
  EXPECT_EQ(robot.link(arm.tcp_link).name, "arm_tcp");

  EXPECT_DOUBLE_EQ(arm.joints[0].lower, -2.9);
  EXPECT_DOUBLE_EQ(arm.joints[0].upper, 2.9);
  EXPECT_DOUBLE_EQ(arm.joints[0].max_velocity, 1.5);
  EXPECT_TRUE(arm.joints[0].axis.isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_DOUBLE_EQ(arm.joints[1].lower, -2.2);
  EXPECT_DOUBLE_EQ(arm.joints[2].upper, 2.6);
  EXPECT_DOUBLE_EQ(arm.joints[3].max_velocity, 2.0);
  for (std::size_t j = 1; j < 4; ++j)
    EXPECT_TRUE(arm.joints[j].axis.isApprox(Eigen::Vector3d::UnitY())) << j;
  // Joint origins as in the file.
  EXPECT_TRUE(robot.link(arm.joints[0].link)
                  .joint_origin.translation()
                  .isApprox(Eigen::Vector3d(0.15, 0, 0.32)));
  EXPECT_TRUE(robot.link(arm.joints[2].link)
                  .joint_origin.translation()
                  .isApprox(Eigen::Vector3d(0.4, 0, 0)));
  // Reach from the shoulder yaw joint: 0.2 + 0.4 + 0.35 + 0.12.
  EXPECT_NEAR(arm.reach, 1.07, 1e-12);

  // The base's collision box, 0.5 m square, from 2 cm to 32 cm above the floor.
  ASSERT_EQ(robot.link(0).collisions.size(), 1u);
  const LinkCollision& base = robot.link(0).collisions[0];
  EXPECT_EQ(base.shape.type, ShapeType::Box);
  EXPECT_TRUE(base.shape.size.isApprox(Eigen::Vector3d(0.5, 0.5, 0.3)));
  EXPECT_NEAR(base.origin.translation().z(), 0.17, 1e-12);
  EXPECT_EQ(robot.link(robot.link_index("arm_turret")).collisions[0].shape.type,
            ShapeType::Cylinder);
  EXPECT_TRUE(robot.link(robot.link_index("arm_tcp")).collisions.empty());
}

TEST(RobotModel, DualArm_HasLeftAndRightArmsBranchingFromTheBase) {
  const RobotModel robot = RobotModel::load(robot_urdf("dual_arm.urdf"));
  EXPECT_EQ(robot.name(), "dual_arm");
  EXPECT_EQ(robot.links().size(), 11u);
  ASSERT_EQ(robot.arms().size(), 2u);
  EXPECT_EQ(robot.arm(0).name, "left");
  EXPECT_EQ(robot.arm(1).name, "right");
  EXPECT_EQ(robot.arm_index("right"), 1u);
  for (const ArmModel& arm : robot.arms()) {
    EXPECT_EQ(arm.dof(), 4u);
    EXPECT_EQ(joint_names(arm).front(), arm.name + "_shoulder_yaw");
    EXPECT_EQ(robot.link(arm.tcp_link).name, arm.name + "_tcp");
    EXPECT_EQ(robot.link(robot.link(arm.joints[0].link).parent).name, "base_link");
  }
  EXPECT_TRUE(robot.link(robot.arm(0).joints[0].link)
                  .joint_origin.translation()
                  .isApprox(Eigen::Vector3d(0.12, 0.16, 0.32)));
  EXPECT_TRUE(robot.link(robot.arm(1).joints[0].link)
                  .joint_origin.translation()
                  .isApprox(Eigen::Vector3d(0.12, -0.16, 0.32)));
  // Links belong to the arm that moves them; the base link to none.
  EXPECT_EQ(robot.link(robot.link_index("left_forearm")).arm, 0);
  EXPECT_EQ(robot.link(robot.link_index("right_gripper")).arm, 1);
  EXPECT_EQ(robot.link(0).arm, -1);
}

TEST(RobotModel, ThreeRevoluteJointsAndFixedJointsInTheChainAreAnArm) {
  const RobotModel robot = RobotModel::load(test_data("three_joint_arm.urdf"));
  ASSERT_EQ(robot.arms().size(), 1u);
  EXPECT_EQ(robot.arm(0).dof(), 3u);
  EXPECT_THAT(link_names(robot, robot.arm(0)),
              ElementsAre("arm_l1", "arm_l2", "hand", "arm_gripper", "arm_tcp"));
}

TEST(RobotModel, UnknownArmAndLinkNamesAreErrors) {
  const RobotModel robot = RobotModel::load(robot_urdf("single_arm.urdf"));
  EXPECT_FALSE(robot.find_arm("left"));
  EXPECT_THAT([&] { robot.arm_index("left"); },
              ::testing::ThrowsMessage<WorldError>(HasSubstr("unknown arm 'left' (arms: arm)")));
  EXPECT_THROW(robot.link_index("hand"), WorldError);
}

// Each bad file: the message names the file and the part at fault.
struct BadUrdf {
  const char* file;
  const char* expected;
};

void PrintTo(const BadUrdf& bad, std::ostream* os) {
  *os << bad.file;
}

class BadUrdfTest : public ::testing::TestWithParam<BadUrdf> {};

TEST_P(BadUrdfTest, GivesAClearError) {
  const BadUrdf& bad = GetParam();
  const std::string path = test_data(bad.file).string();
  try {
    RobotModel::load(path);
    FAIL() << bad.file << " loaded";
  } catch (const WorldError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path + ":")) << e.what();
    EXPECT_THAT(e.what(), HasSubstr(bad.expected)) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    RobotModel, BadUrdfTest,
    ::testing::Values(
        BadUrdf{"not_xml.urdf", "does not parse as URDF"}, BadUrdf{"missing_link.urdf", "hand"},
        BadUrdf{"mesh.urdf",
                "mesh.urdf:24:26: link 'hand': mesh 'package://hand.stl': 'package://hand.stl' "
                "is not of the form package://PACKAGE/PATH/TO/FILE"},
        BadUrdf{"short_arm.urdf",
                "arm 'arm' (the chain from 'base_link' to 'arm_gripper') has 2 "
                "revolute joint(s); an arm needs at least 3"},
        BadUrdf{"missing_tcp.urdf", "arm 'arm': missing TCP link 'arm_tcp'"},
        // A prismatic joint on a named arm's chain is held (a declared group may take it).
        BadUrdf{"prismatic.urdf", "has 2 revolute joint(s); an arm needs at least 3"},
        BadUrdf{"no_arm.urdf", "no arm found"},
        BadUrdf{"does_not_exist.urdf", "cannot read the file"},
        // Found by fuzzing: each was accepted (urdfdom drops a collision or inertial it cannot
        // parse and returns the model) or recursed without end; each is refused at its
        // element's line, which urdfdom does not report.
        BadUrdf{"self_loop.urdf", ":38: joint 'loop': its child is its parent ('arm_tcp')"},
        BadUrdf{"nan_box.urdf", ":30: does not parse as URDF: Unable to parse component [nan]"},
        BadUrdf{"zero_box.urdf",
                ":31: link 'arm_gripper': collision size 0 must be a positive number"},
        BadUrdf{"negative_cylinder.urdf",
                ":24: link 'hand': collision radius -0.02 must be a positive number"},
        BadUrdf{"nan_sphere.urdf",
                ":23: does not parse as URDF: radius [nan] is not a valid float"},
        BadUrdf{"word_mass.urdf", ":11: does not parse as URDF"},
        BadUrdf{"nan_mass.urdf",
                ":11: does not parse as URDF: Inertial: mass [nan] is not a float"},
        BadUrdf{"negative_mass.urdf", ":12: link 'arm_l1': mass -2 must be a finite number"},
        BadUrdf{"negative_inertia.urdf", ":12: link 'arm_l1': inertia iyy -1 must be a finite"},
        BadUrdf{"nan_limit.urdf",
                ":12: does not parse as URDF: lower value (nan) is not a valid float"},
        // Found by scripts/mutation-check.py: urdfdom hands the text of a number it cannot
        // parse to printf as the format, so "%n" aborted the program (glibc: "%n in writable
        // segment detected") and "%s" read stray memory.
        BadUrdf{"percent_mass.urdf",
                ":12: <mass> value=\"%s%s%n\": a '%' is refused in a URDF attribute"},
        BadUrdf{"percent_box.urdf",
                ":31: <box> size=\"0.04 %n 0.03\": a '%' is refused in a URDF attribute"}),
    [](const auto& info) {
      std::string name = info.param.file;
      return name.substr(0, name.find('.'));
    });

// Writes `text` to a file of its own under the test's temporary folder.
std::filesystem::path write_temp(const std::string& name, const std::string& text) {
  const std::filesystem::path file = std::filesystem::path(::testing::TempDir()) / name;
  std::ofstream(file) << text;
  return file;
}

TEST(RobotModel, ALongChainIsRefusedWithTheLinkCount) {
  // 12 000 links overflowed the stack of the recursive tree walk.
  std::string urdf = "<robot name=\"chain\">\n<link name=\"l0\"/>\n";
  for (int i = 1; i <= 12000; ++i) {
    urdf += "<link name=\"l" + std::to_string(i) + "\"/><joint name=\"j" + std::to_string(i) +
            "\" type=\"fixed\"><parent link=\"l" + std::to_string(i - 1) + "\"/><child link=\"l" +
            std::to_string(i) + "\"/></joint>\n";
  }
  urdf += "</robot>\n";
  const auto file = write_temp("chain.urdf", urdf);
  EXPECT_THAT([&] { RobotModel::load(file); },
              ThrowsMessage<WorldError>(HasSubstr(
                  file.string() + ": the robot has 12001 links; at most 1000 are supported")));
}

TEST(RobotModel, DeepNestingIsRefusedBeforeTheXmlParserRecurses) {
  std::string urdf = "<?xml version=\"1.0\"?>\n<!-- <a><a><a> -->\n<robot name=\"deep\">\n";
  for (int i = 0; i < 30000; ++i)
    urdf += "<a x=\"1>2\">";
  const auto file = write_temp("deep.urdf", urdf);
  EXPECT_THAT([&] { RobotModel::load(file); },
              ThrowsMessage<WorldError>(
                  HasSubstr(file.string() + ":4: elements nest deeper than 100 levels")));
}

TEST(RobotModel, APercentInACommentOrAMeshFileNameIsNotRefusedForIt) {
  // A URI may be percent-encoded, and urdfdom never formats a file name; comments are not
  // attributes, and a quoted '>' does not end the tag.
  const auto file = write_temp("percent_ok.urdf", R"(<?xml version="1.0"?>
<!-- 100% of the links: <link name="%n"/> -->
<robot name="r" x='a>b'>
  <link name="hand"><collision><geometry><mesh filename="package://hand%20x.stl"/></geometry>
  </collision></link>
</robot>
)");
  try {
    RobotModel::load(file);
    FAIL() << "loaded";
  } catch (const WorldError& e) {
    EXPECT_THAT(e.what(), HasSubstr("mesh 'package://hand%20x.stl'")) << e.what();
  }
}

TEST(RobotModel, MissingLinkErrorSaysWhichJointNamesIt) {
  try {
    RobotModel::load(test_data("missing_link.urdf"));
    FAIL();
  } catch (const WorldError& e) {
    EXPECT_THAT(e.what(), HasSubstr("does not parse as URDF"));
    EXPECT_THAT(e.what(), HasSubstr("wrist"));
  }
}

TEST(SceneValidation, NamesTheScenePartAtFault) {
  SceneSpec s = testing::robot_scene();
  s.robot.arm_start = {{"left", {0, 0, 0, 0}}};
  EXPECT_THAT([&] { Simulation sim(s); },
              ::testing::ThrowsMessage<WorldError>(
                  HasSubstr("scene: robot.arm_start: unknown arm 'left' (robot 'single_arm')")));

  s = testing::robot_scene();
  s.robot.initially_held = {{"arm", "cube"}};
  EXPECT_THAT([&] { Simulation sim(s); },
              ::testing::ThrowsMessage<WorldError>(
                  HasSubstr("scene: robot.initially_held: unknown object 'cube'")));

  s = testing::robot_scene();
  s.objects = {testing::cube("cube", {1, 1, 0.025}), testing::cube("cube", {2, 1, 0.025})};
  EXPECT_THAT([&] { Simulation sim(s); },
              ::testing::ThrowsMessage<WorldError>(HasSubstr("object 'cube': the name is taken")));

  s = testing::robot_scene();
  EventSpec e;
  e.name = "throw";
  e.kind = EventSpec::Kind::TeleportObject;
  e.at_time = 1.0;
  e.target = "bal";
  s.events = {e};
  EXPECT_THAT([&] { Simulation sim(s); }, ::testing::ThrowsMessage<WorldError>(HasSubstr(
                                              "scene: event 'throw': unknown object 'bal'")));

  s = testing::robot_scene();
  s.robot.urdf = test_data("mesh.urdf");
  EXPECT_THAT([&] { Simulation sim(s); }, ::testing::ThrowsMessage<WorldError>(
                                              HasSubstr("link 'hand': mesh 'package://hand.stl'")));
}

}  // namespace
}  // namespace pabt::world
