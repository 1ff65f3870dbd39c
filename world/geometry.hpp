#pragma once

// Small geometric helpers shared by the world's parts (no physics, no collision library).

#include <cmath>
#include <memory>
#include <utility>

#include <Eigen/Geometry>

#include "world/scene_spec.hpp"

namespace pabt::world {

struct CollisionMesh;

/// One primitive (or mesh) of a body, placed in the body frame.
struct ShapePart {
  // A constructor rather than an aggregate, so that `{shape, local}` stays the spelling of a
  // primitive part without a warning for the missing `mesh`.
  ShapePart(Shape s = {}, const Eigen::Isometry3d& l = Eigen::Isometry3d::Identity(),
            std::shared_ptr<const CollisionMesh> m = nullptr)
      : shape(s), local(l), mesh(std::move(m)) {}

  Shape shape;  ///< for a mesh, the size of its bounding box
  Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
  /// When set, the geometry is this mesh's convex hull (world/mesh_loader.hpp), not `shape`.
  std::shared_ptr<const CollisionMesh> mesh;
};

/// A pose from a position and a yaw about the world z axis.
inline Eigen::Isometry3d make_pose(const Eigen::Vector3d& position, double yaw = 0.0) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = position;
  t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

/// The pose of a piece of furniture: Rz(yaw)·Ry(pitch)·Rx(roll) at its centre.
inline Eigen::Isometry3d furniture_pose(const FurnitureSpec& f) {
  Eigen::Isometry3d t = make_pose(f.position, f.yaw);
  t.linear() = t.linear() * Eigen::AngleAxisd(f.pitch, Eigen::Vector3d::UnitY()) *
               Eigen::AngleAxisd(f.roll, Eigen::Vector3d::UnitX());
  return t;
}

/// The heading of a pose's x axis projected on the floor (radians).
inline double yaw_of(const Eigen::Isometry3d& t) {
  const Eigen::Vector3d x = t.linear().col(0);
  return std::atan2(x.y(), x.x());
}

/// Distance from point `p` (world) to the surface of `shape` placed at `pose`; 0 inside.
double point_shape_distance(const Shape& shape, const Eigen::Isometry3d& pose,
                            const Eigen::Vector3d& p);

/// True when `p` lies inside the axis-aligned box [min, max].
inline bool inside_box(const Eigen::Vector3d& p, const Eigen::Vector3d& min,
                       const Eigen::Vector3d& max) {
  return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
}

}  // namespace pabt::world
