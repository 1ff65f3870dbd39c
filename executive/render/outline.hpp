#pragma once

// The outline of a solid in an orthographic view: what it covers when seen from above (the
// x-y plane) or from the side (the x-z plane). A convex body's projection is the convex hull
// of its projected points, so boxes (their corners), cylinders (their rims, sampled) and
// meshes (their hulls' corners) become polygons; a sphere is a circle.

#include <vector>

#include <Eigen/Core>

#include "executive/render/scene_snapshot.hpp"

namespace pabt::executive::render {

enum class ViewAxis {
  Top,   ///< seen from +z: (x, y)
  Side,  ///< seen from -y: (x, z)
};

/// A point of the world in a view's plane (metres).
Eigen::Vector2d project(ViewAxis view, const Eigen::Vector3d& p);

struct Outline {
  bool circle = false;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< circle
  double radius = 0.0;                               ///< circle
  std::vector<Eigen::Vector2d> polygon;              ///< counter-clockwise, metres
  Eigen::Vector2d min() const;
  Eigen::Vector2d max() const;
};

Outline outline(const Solid& solid, ViewAxis view);

/// The convex hull of `points`, counter-clockwise, without repeated or collinear corners.
std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> points);

/// The lowest and highest z of a solid (for the order in which the top view draws).
double lowest_z(const Solid& solid);
double highest_z(const Solid& solid);

}  // namespace pabt::executive::render
