#pragma once

// Reads the `<mesh>` collision elements of a URDF for `RobotModel::load`: resolves the file
// name (world/package_resolver.hpp), loads the mesh (world/mesh_loader.hpp), and on failure
// names the place in the URDF text, which urdfdom does not keep.

#include <filesystem>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "world/package_resolver.hpp"
#include "world/robot_model.hpp"

namespace pabt::world {

class LinkMeshReader {
 public:
  LinkMeshReader(std::filesystem::path urdf, std::string text, PackageResolver resolver);

  /// The collision element `collision` (0-based, in file order) of link `link`, a mesh
  /// `filename` scaled by `scale`, placed at `origin`. Throws `WorldError`
  /// "URDF:LINE:COL: link 'L': mesh 'F': why" when it cannot be loaded.
  LinkCollision read(std::string_view link, std::size_t collision, const std::string& filename,
                     const Eigen::Vector3d& scale, const Eigen::Isometry3d& origin) const;

  /// "LINE:COL" of the `<mesh` tag of that collision element (or, with `element` "visual",
  /// of that `<visual>` element) in `text` (1-based); "1:1" when the text does not show it
  /// plainly (the error still names the link).
  static std::string mesh_position(std::string_view text, std::string_view link,
                                   std::size_t collision, std::string_view element = "collision");

 private:
  std::filesystem::path urdf_;
  std::string text_;
  PackageResolver resolver_;
};

}  // namespace pabt::world
