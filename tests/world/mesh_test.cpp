// Collision meshes: STL, OBJ and COLLADA read through Assimp with the URDF scale; the bad
// files refused with the URDF line; a robot whose links are meshes collides like the same
// robot built from primitives.

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_scenes.hpp"
#include "world/collision_scene.hpp"
#include "world/geometry.hpp"
#include "world/mesh_loader.hpp"
#include "world/robot_model.hpp"
#include "world/world_error.hpp"

namespace pabt::world {
namespace {

using ::testing::HasSubstr;
using testing::robot_urdf;
using testing::test_data;
using ::testing::ThrowsMessage;
namespace fs = std::filesystem;

const PackageMap kMeshArmPackages = {{"pabt_mesh_arm", robot_urdf("pabt_mesh_arm")}};

TEST(MeshLoader, StlAndObjCubesAreScaledPerAxis) {
  for (const char* file : {"meshes/cube.stl", "meshes/cube.obj"}) {
    const auto mesh = load_collision_mesh(test_data(file), {0.5, 0.4, 0.3});
    EXPECT_EQ(mesh->triangles.size(), 12u) << file;
    EXPECT_EQ(mesh->hull_vertices.size(), 8u) << file;
    EXPECT_EQ(mesh->hull_face_count, 6) << file;  // coplanar triangles merge into quads
    EXPECT_TRUE(mesh->max.isApprox(Eigen::Vector3d(0.25, 0.2, 0.15))) << file;
    EXPECT_TRUE(mesh->min.isApprox(Eigen::Vector3d(-0.25, -0.2, -0.15))) << file;
  }
}

TEST(MeshLoader, ColladaCylinderKeepsItsZAxis) {
  // Assimp turns a Z_UP COLLADA file to Y-up through the root node; a URDF mesh stays Z-up.
  const auto mesh = load_collision_mesh(test_data("meshes/cylinder.dae"), {0.06, 0.06, 0.2});
  EXPECT_NEAR(mesh->max.z(), 0.1, 1e-9);
  EXPECT_NEAR(mesh->min.z(), -0.1, 1e-9);
  EXPECT_NEAR(mesh->max.x(), 0.06, 1e-9);
  EXPECT_EQ(mesh->hull_vertices.size(), 48u);
}

TEST(MeshLoader, BadFilesAreRefusedWithTheReason) {
  const auto load = [](const char* file) { load_collision_mesh(test_data(file), {1, 1, 1}); };
  EXPECT_THAT([&] { load("meshes/none.stl"); },
              ThrowsMessage<WorldError>(HasSubstr("mesh file not found")));
  EXPECT_THAT([&] { load("meshes/empty.stl"); },
              ThrowsMessage<WorldError>(HasSubstr("the mesh file is empty")));
  EXPECT_THAT([&] { load("meshes/lines.obj"); },
              ThrowsMessage<WorldError>(HasSubstr("no triangles")));
  EXPECT_THAT([&] { load("meshes/flat.stl"); }, ThrowsMessage<WorldError>(HasSubstr("flat")));
  EXPECT_THAT([&] { load("meshes/garbage.dae"); },
              ThrowsMessage<WorldError>(HasSubstr("cannot read the mesh")));
}

// The URDF `mesh.urdf` with the hand's mesh file name replaced, written to the build's temp.
fs::path urdf_with_mesh(const std::string& name, const std::string& filename) {
  std::ifstream in(test_data("mesh.urdf"));
  std::string text((std::istreambuf_iterator<char>(in)), {});
  text.replace(text.find("package://hand.stl"), 18, filename);
  const fs::path out = fs::temp_directory_path() / ("pabt_mesh_test_" + name + ".urdf");
  std::ofstream(out) << text;
  return out;
}

TEST(MeshLoader, RobotErrorsNameTheUrdfLineOfTheMesh) {
  struct Case {
    const char* name;
    std::string filename;
    const char* expected;
  };
  const std::string data = test_data("meshes").string();
  const Case cases[] = {
      {"missing", "missing.stl", "mesh file not found (resolved to "},
      {"package", "package://nowhere/hand.stl", "unknown package 'nowhere'"},
      {"empty", "file://" + data + "/empty.stl", "the mesh file is empty"},
      {"lines", data + "/lines.obj", "the mesh has no triangles"},
  };
  for (const Case& c : cases) {
    const fs::path urdf = urdf_with_mesh(c.name, c.filename);
    EXPECT_THAT([&] { RobotModel::load(urdf); },
                ThrowsMessage<WorldError>(HasSubstr(urdf.string() + ":24:26: link 'hand': mesh '" +
                                                    c.filename + "': " + c.expected)))
        << c.name;
  }
  // Found relative to the URDF, the mesh loads.
  const fs::path ok = urdf_with_mesh("relative", "meshes/cube.stl");
  fs::create_directories(ok.parent_path() / "meshes");
  fs::copy_file(test_data("meshes/cube.stl"), ok.parent_path() / "meshes/cube.stl",
                fs::copy_options::overwrite_existing);
  EXPECT_NE(RobotModel::load(ok).link(RobotModel::load(ok).link_index("hand")).collisions[0].mesh,
            nullptr);
}

TEST(MeshRobot, LoadsThroughThePackageMapWithEveryLinkAMesh) {
  const RobotModel robot = RobotModel::load(robot_urdf("mesh_arm.urdf"), kMeshArmPackages);
  int meshes = 0;
  for (const LinkModel& l : robot.links())
    for (const LinkCollision& c : l.collisions) {
      EXPECT_NE(c.mesh, nullptr) << l.name;
      ++meshes;
    }
  EXPECT_EQ(meshes, 5);
  EXPECT_THAT([] { RobotModel::load(robot_urdf("mesh_arm.urdf")); },
              ThrowsMessage<WorldError>(HasSubstr("unknown package 'pabt_mesh_arm'")));
}

// The mesh robot and single_arm (the same shapes as primitives) agree on which configurations
// touch a box placed in the arm's way, and on self-collision.
TEST(MeshRobot, CollidesLikeThePrimitiveRobot) {
  const RobotModel mesh = RobotModel::load(robot_urdf("mesh_arm.urdf"), kMeshArmPackages);
  const RobotModel prim = RobotModel::load(robot_urdf("single_arm.urdf"));
  CollisionScene mesh_scene(mesh), prim_scene(prim);
  for (CollisionScene* s : {&mesh_scene, &prim_scene})
    s->add_body("block", BodyCategory::Object, {ShapePart(Shape::box(0.1, 0.1, 0.1))},
                make_pose({0.75, 0.0, 0.55}));
  int agree = 0, colliding = 0, total = 0;
  for (int i = -16; i <= 16; ++i)
    for (int k = -8; k <= 8; ++k) {
      const ArmJoints q = {{0.0, 0.1 * i, 0.3 * k, 0.0}};
      const bool m = mesh_scene.robot_config_free(Pose2{}, q);
      const bool p = prim_scene.robot_config_free(Pose2{}, q);
      agree += m == p;
      ++total;
      colliding += !p;
    }
  // The 24-sided cylinder hull is within 1 % of the cylinder: a handful of grazing
  // configurations may differ, no more.
  EXPECT_EQ(total, 33 * 17);
  EXPECT_GT(colliding, 20);
  EXPECT_LT(colliding, total - 20);
  EXPECT_GE(agree, total - 3);
}

}  // namespace
}  // namespace pabt::world
