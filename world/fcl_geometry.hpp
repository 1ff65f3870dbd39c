#pragma once

// FCL geometry for a body part, for the FCL scene (collision_scene.cpp) and the self-collision
// sampling (self_collision_matrix.cpp). Private to world/ (not installed): it brings FCL's
// headers with it.

#include <memory>
#include <vector>

#include <fcl/geometry/collision_geometry.h>
#include <fcl/narrowphase/collision_object.h>

#include "world/geometry.hpp"

namespace pabt::world {

/// A box, sphere or cylinder as FCL's primitive; a mesh as its convex hull (`fcl::Convex`)
/// when `CollisionMesh::collides_as_hull`, else as an `OBBRSS` BVH model of its triangles
/// (world/mesh_loader.hpp states the rule). Throws WorldError for an unknown shape type.
std::shared_ptr<fcl::CollisionGeometryd> make_fcl_geometry(const ShapePart& part);

/// Appends points, in the frame `object` is placed in, whose convex hull holds the object: a
/// box's corners, a hull's or a triangle model's vertices, a prism about a cylinder and a cube
/// about a sphere; for any other geometry the corners of its bounding box.
void append_bounding_points(const fcl::CollisionObjectd& object, std::vector<Eigen::Vector3d>& out);

}  // namespace pabt::world
