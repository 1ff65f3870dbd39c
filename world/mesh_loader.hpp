#pragma once

// Collision meshes for robot links: an STL, COLLADA (.dae) or OBJ file read through Assimp,
// scaled as the URDF's `<mesh scale>` says, and reduced to its convex hull, which is what both
// the FCL scene (fcl::Convex) and Bullet (btConvexHullShape) collide with. docs/world.md gives
// the rule and why.

#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace pabt::world {

struct CollisionMesh {
  std::filesystem::path source;
  /// The file's triangles, scaled, in the frame of the URDF `<collision>` element.
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
  /// The convex hull: its corners and its faces in FCL's layout (for each face, the number of
  /// corners, then their indices in `hull_vertices`, counter-clockwise seen from outside).
  std::vector<Eigen::Vector3d> hull_vertices;
  std::vector<int> hull_faces;
  int hull_face_count = 0;
  Eigen::Vector3d min = Eigen::Vector3d::Zero();  ///< bounding box of `vertices`
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
};

/// Reads `file` and multiplies every vertex by `scale` (per axis). Throws `WorldError` with a
/// message that does not name the file (the caller says where it was asked for) when the file
/// is missing or unreadable, Assimp cannot import it, it holds no triangles, or its hull has
/// no volume (a flat mesh cannot be a solid link).
std::shared_ptr<const CollisionMesh> load_collision_mesh(const std::filesystem::path& file,
                                                         const Eigen::Vector3d& scale);

}  // namespace pabt::world
