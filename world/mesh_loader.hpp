#pragma once

// Collision meshes for robot links: an STL, COLLADA (.dae) or OBJ file read through Assimp,
// scaled as the URDF's `<mesh scale>` says, with its convex hull and the rule that says whether
// the hull stands in for the mesh faithfully enough. Bullet (btConvexHullShape, kinematic link
// bodies) always collides the hull; the FCL scene collides the hull when `collides_as_hull`,
// else the triangles (world/fcl_geometry.hpp). docs/world.md gives the rule and why.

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
  /// m³. `volume` is the mesh's own, known only when `closed`: every edge is shared by
  /// exactly two triangles that run along it in opposite directions (a consistently oriented
  /// closed surface, whose enclosed volume the divergence theorem gives).
  double hull_volume = 0.0;
  double volume = 0.0;
  bool closed = false;
  /// The FCL scene's choice, `hull_is_faithful(*this)`.
  bool collides_as_hull = true;
};

/// The hull may add at most this fraction of the mesh's own volume and still stand in for it
/// (10 %): a box, a cylinder or a rounded shell stays within it, while a real concavity does
/// not: an L of three unit cubes has a hull 1.17 times its volume, a U of a 3 x 1 palm and two
/// 1 x 1 fingers 1.2 times, a tube with a flange at one end more. BVH models are exact but cost
/// a tree traversal per pair, and miss a body wholly inside the mesh; hulls are solid.
inline constexpr double kMaxHullExcess = 0.1;

/// The rule for a link mesh in FCL: its convex hull when the mesh is not closed (its volume is
/// unknown, and the hull is the safe solid) or when the hull's volume is within
/// `1 + kMaxHullExcess` of the mesh's; otherwise its triangles, so that what lies in a
/// concavity is free.
bool hull_is_faithful(const CollisionMesh& mesh);

/// A mesh file's triangles, scaled, in the frame of the URDF element that names it.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
};

/// Reads `file` through Assimp (every node of its scene, in the file's own frame: Z up, as a
/// URDF reads it) and multiplies every vertex by `scale` (per axis). Throws `WorldError` with
/// a message that does not name the file when the file is missing, empty or unreadable,
/// Assimp cannot import it, or it holds no triangles. Visual meshes are read with this alone.
TriangleMesh load_triangle_mesh(const std::filesystem::path& file, const Eigen::Vector3d& scale);

/// Fills `mesh`'s hull (`hull_vertices`, `hull_faces`, `hull_face_count`, `hull_volume`) from
/// its `vertices` (Bullet's btConvexHullComputer). Throws `WorldError` when the hull is flat.
void compute_convex_hull(CollisionMesh& mesh);

/// `load_triangle_mesh`, with the hull and the rule on top. Throws `WorldError` with a
/// message that does not name the file (the caller says where it was asked for) when the file
/// is missing or unreadable, Assimp cannot import it, it holds no triangles, or its hull has
/// no volume (a flat mesh cannot be a solid link).
std::shared_ptr<const CollisionMesh> load_collision_mesh(const std::filesystem::path& file,
                                                         const Eigen::Vector3d& scale);

}  // namespace pabt::world
