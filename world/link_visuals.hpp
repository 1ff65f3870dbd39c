#pragma once

// The visual geometry of a robot's links (URDF `<visual>`), for drawing only: the replay page
// draws it where the trace poses each link. The world never collides it, so it is read apart
// from `RobotModel::load` (a run does not pay for it, and a visual that cannot be read costs
// a drawing, not a run). Meshes go through the collision meshes' Assimp reader
// (world/mesh_loader.hpp) with the URDF `scale` and the same `package://` resolution
// (world/package_resolver.hpp).

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "world/mesh_loader.hpp"
#include "world/scene_spec.hpp"

namespace pabt::world {

/// One `<visual>` element of a link, placed in the link frame.
struct LinkVisual {
  /// A box, cylinder (along z) or sphere centred on `origin`; for a mesh, its bounding box.
  Shape shape;
  /// The URDF `<origin>`: where the primitive's centre, or the mesh's own frame, stands.
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  /// The mesh, scaled (null for a primitive). Links that name one file at one scale share it.
  std::shared_ptr<const TriangleMesh> mesh;
  /// The `<material>`'s colour, when it gives one (a material by name is looked up among the
  /// URDF's top-level materials, as urdfdom does).
  std::optional<Color> color;
};

/// What a URDF says its links look like.
struct RobotVisuals {
  std::string robot;  ///< the URDF's `<robot name>`
  /// Link name → its visual elements, in file order. A link without `<visual>`, or one of
  /// whose visuals could not be read, is absent: the page draws its collision geometry.
  std::map<std::string, std::vector<LinkVisual>, std::less<>> links;
  /// One line per link left out for a visual that could not be read:
  /// "URDF:LINE:COL: link 'L': visual mesh 'F': why".
  std::vector<std::string> problems;
};

/// Reads the `<visual>` elements of `urdf`. `package://` URIs are looked up in `packages`,
/// then in `PABT_PACKAGE_PATH`. Throws `WorldError` ("URDF: why") when the file cannot be read
/// or does not parse; a visual that cannot be read goes to `problems`.
RobotVisuals load_robot_visuals(const std::filesystem::path& urdf, const PackageMap& packages);

}  // namespace pabt::world
