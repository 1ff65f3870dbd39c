// Visual geometry for the replay page: primitives with their origin and material colour,
// meshes through the collision meshes' reader with the URDF scale and package:// resolution,
// one mesh object per file and scale, and a visual that cannot be read named with its line
// while its link falls back to collision geometry.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_scenes.hpp"
#include "world/link_visuals.hpp"
#include "world/world_error.hpp"

namespace pabt::world {
namespace {

using ::testing::HasSubstr;
using testing::test_data;

RobotVisuals visual_bot() {
  return load_robot_visuals(test_data("visuals.urdf"), {{"vis", test_data("")}});
}

TEST(LinkVisuals, PrimitivesKeepTheirOriginAndMaterialColour) {
  const RobotVisuals v = visual_bot();
  EXPECT_EQ(v.robot, "visual_bot");
  const std::vector<LinkVisual>& base = v.links.at("base_link");
  ASSERT_EQ(base.size(), 2u);
  EXPECT_EQ(base[0].shape.type, ShapeType::Box);
  EXPECT_TRUE(base[0].shape.size.isApprox(Eigen::Vector3d(0.4, 0.3, 0.2)));
  EXPECT_TRUE(base[0].origin.translation().isApprox(Eigen::Vector3d(0, 0, 0.1)));
  ASSERT_TRUE(base[0].color) << "the top-level material the visual names";
  EXPECT_FLOAT_EQ(base[0].color->g, 0.5f);
  EXPECT_EQ(base[1].shape.type, ShapeType::Cylinder);
  EXPECT_FALSE(base[1].color) << "no material";
}

TEST(LinkVisuals, MeshesAreScaledAndSharedPerFileAndScale) {
  const RobotVisuals v = visual_bot();
  const LinkVisual& hand = v.links.at("hand").at(0);
  ASSERT_TRUE(hand.mesh);
  EXPECT_EQ(hand.mesh->triangles.size(), 12u);
  EXPECT_EQ(hand.mesh->vertices.size(), 8u);
  for (const Eigen::Vector3d& p : hand.mesh->vertices)
    EXPECT_TRUE(p.cwiseAbs().isApprox(Eigen::Vector3d(0.1, 0.05, 0.025))) << p.transpose();
  EXPECT_TRUE(hand.shape.size.isApprox(Eigen::Vector3d(0.2, 0.1, 0.05))) << "its bounding box";
  EXPECT_EQ(v.links.at("twin").at(0).mesh, hand.mesh) << "one mesh for both links";
  EXPECT_TRUE(v.links.count("flat")) << "a flat mesh is no solid, but it can be drawn";
}

TEST(LinkVisuals, AnUnreadableVisualNamesItsLineAndLeavesItsLinkToCollisionShapes) {
  const RobotVisuals v = visual_bot();
  EXPECT_EQ(v.links.count("broken"), 0u);
  EXPECT_EQ(v.links.count("bare"), 0u) << "no <visual>";
  ASSERT_EQ(v.problems.size(), 1u);
  EXPECT_THAT(v.problems[0], HasSubstr("visuals.urdf:34:"));
  EXPECT_THAT(v.problems[0],
              HasSubstr("link 'broken': visual mesh 'package://vis/meshes/none.stl'"));
  EXPECT_THAT(v.problems[0], HasSubstr("mesh file not found"));
  EXPECT_THROW(load_robot_visuals(test_data("none.urdf"), {}), WorldError);
}

}  // namespace
}  // namespace pabt::world
