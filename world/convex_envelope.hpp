#pragma once

// One convex body that bounds a set of points with a margin: the broad phase of the FCL
// scene's robot queries (collision_scene.cpp), where it stands for the whole robot at fixed
// joints.

#include <memory>
#include <span>

#include <Eigen/Core>

#include "world/mesh_loader.hpp"

namespace pabt::world {

/// The convex hull of `points`, grown about its centroid until every face lies at least
/// `margin` metres beyond every point (scaling a convex body about an inner point by s > 1
/// moves each face outwards by (s - 1) times its distance from that point; the growth also
/// covers the rounding of Bullet's single-precision hull, whose corners can lie ~1e-4 of the
/// extent off the points). Only the `hull_*` fields and the box are filled. Null when the
/// points span no volume (fewer than four, or all in a plane).
std::shared_ptr<const CollisionMesh> convex_envelope(std::span<const Eigen::Vector3d> points,
                                                     double margin);

}  // namespace pabt::world
