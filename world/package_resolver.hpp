#pragma once

// Where the file behind a URDF `<mesh filename="...">` is: `package://PKG/rest` (ROS's spelling
// of "the folder of package PKG"), `file:///absolute/path`, or a plain path, absolute or
// relative to the URDF's folder.
//
// A package's folder is looked up first in the scenario's `robot.packages` map, then in every
// folder of the search path (`PABT_PACKAGE_PATH`, colon-separated, like ROS's
// ROS_PACKAGE_PATH): the first `DIR/PKG` that is a folder wins.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "world/scene_spec.hpp"

namespace pabt::world {

class PackageResolver {
 public:
  /// `packages`: absolute folders; `search_path`: folders that hold package folders.
  PackageResolver(PackageMap packages, std::vector<std::filesystem::path> search_path);

  /// The search path in `PABT_PACKAGE_PATH` (empty entries skipped; empty when unset).
  static std::vector<std::filesystem::path> search_path_from_environment();
  /// A colon-separated list of folders, as `PABT_PACKAGE_PATH` holds it.
  static std::vector<std::filesystem::path> parse_search_path(std::string_view list);

  /// The file `uri` names, for a URDF in folder `urdf_dir`. Throws `WorldError` with a
  /// message (no file name: the caller adds where the URI was written) for an unknown
  /// package, an unsupported scheme or an empty path. Does not check that the file exists.
  std::filesystem::path resolve(std::string_view uri, const std::filesystem::path& urdf_dir) const;

 private:
  std::filesystem::path package_dir(std::string_view package) const;
  PackageMap packages_;
  std::vector<std::filesystem::path> search_path_;
};

}  // namespace pabt::world
