// Resolving mesh URIs: package:// through the scenario's map, then the search path; file://;
// paths relative to the URDF.

#include <cstdlib>
#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_scenes.hpp"
#include "world/package_resolver.hpp"
#include "world/world_error.hpp"

namespace pabt::world {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
namespace fs = std::filesystem;

TEST(PackageResolver, PackageUriUsesTheScenarioMapFirst) {
  const PackageResolver r({{"arm_description", "/opt/arm"}}, {testing::test_data("")});
  EXPECT_EQ(r.resolve("package://arm_description/meshes/link.stl", "/urdf"),
            fs::path("/opt/arm/meshes/link.stl"));
}

TEST(PackageResolver, PackageUriFallsBackToTheSearchPath) {
  // tests/world/data holds a folder "meshes": as a package, it is found under the data folder.
  const fs::path data = testing::test_data("");
  const PackageResolver r({}, {"/nonexistent", data});
  EXPECT_EQ(r.resolve("package://meshes/cube.stl", "/urdf"),
            (data / "meshes/cube.stl").lexically_normal());
}

TEST(PackageResolver, UnknownPackageAndMalformedUrisAreErrors) {
  const PackageResolver r({}, {"/nonexistent"});
  EXPECT_THAT([&] { r.resolve("package://nowhere/a.stl", "/u"); },
              ThrowsMessage<WorldError>(HasSubstr("unknown package 'nowhere'")));
  EXPECT_THAT([&] { r.resolve("package://nowhere", "/u"); },
              ThrowsMessage<WorldError>(HasSubstr("is not of the form")));
  EXPECT_THAT([&] { r.resolve("http://example.com/a.stl", "/u"); },
              ThrowsMessage<WorldError>(HasSubstr("only package://, file://")));
  EXPECT_THAT([&] { r.resolve("file://relative/a.stl", "/u"); },
              ThrowsMessage<WorldError>(HasSubstr("needs an absolute path")));
}

TEST(PackageResolver, FileUrisAndPlainPaths) {
  const PackageResolver r({}, {});
  EXPECT_EQ(r.resolve("file:///m/a.dae", "/u"), fs::path("/m/a.dae"));
  EXPECT_EQ(r.resolve("meshes/../m/a.obj", "/robots"), fs::path("/robots/m/a.obj"));
  EXPECT_EQ(r.resolve("/abs/a.obj", "/robots"), fs::path("/abs/a.obj"));
}

TEST(PackageResolver, SearchPathIsColonSeparatedWithEmptyEntriesSkipped) {
  EXPECT_THAT(PackageResolver::parse_search_path("/a::/b/c:"),
              ElementsAre(fs::path("/a"), fs::path("/b/c")));
  EXPECT_TRUE(PackageResolver::parse_search_path("").empty());
  ::setenv("PABT_PACKAGE_PATH", "/x:/y", 1);
  EXPECT_THAT(PackageResolver::search_path_from_environment(),
              ElementsAre(fs::path("/x"), fs::path("/y")));
  ::unsetenv("PABT_PACKAGE_PATH");
  EXPECT_TRUE(PackageResolver::search_path_from_environment().empty());
}

}  // namespace
}  // namespace pabt::world
