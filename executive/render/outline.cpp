#include "executive/render/outline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "world/mesh_loader.hpp"

namespace pabt::executive::render {

namespace {

// Points on a cylinder's rim per cap: the hull of 2 x 48 points is within 0.2 % of the radius.
constexpr int kRimPoints = 48;

// The solid's corners in the world (every solid but a sphere).
std::vector<Eigen::Vector3d> corners(const Solid& s) {
  std::vector<Eigen::Vector3d> out;
  if (s.mesh) {
    const auto& v = s.mesh->hull_vertices.empty() ? s.mesh->vertices : s.mesh->hull_vertices;
    for (const Eigen::Vector3d& p : v)
      out.push_back(s.pose * p);
    return out;
  }
  if (s.shape.type == world::ShapeType::Box) {
    const Eigen::Vector3d h = 0.5 * s.shape.size;
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d c((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                              (i & 4) ? h.z() : -h.z());
      out.push_back(s.pose * c);
    }
    return out;
  }
  const double r = s.shape.radius, half = 0.5 * s.shape.length;
  for (int i = 0; i < kRimPoints; ++i) {
    const double a = 2.0 * M_PI * i / kRimPoints;
    for (double z : {-half, half})
      out.push_back(s.pose * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), z));
  }
  return out;
}

bool is_sphere(const Solid& s) {
  return !s.mesh && s.shape.type == world::ShapeType::Sphere;
}

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

}  // namespace

Eigen::Vector2d project(ViewAxis view, const Eigen::Vector3d& p) {
  return view == ViewAxis::Top ? Eigen::Vector2d(p.x(), p.y()) : Eigen::Vector2d(p.x(), p.z());
}

Eigen::Vector2d Outline::min() const {
  if (circle) return centre - Eigen::Vector2d::Constant(radius);
  Eigen::Vector2d m = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  for (const auto& p : polygon)
    m = m.cwiseMin(p);
  return m;
}

Eigen::Vector2d Outline::max() const {
  if (circle) return centre + Eigen::Vector2d::Constant(radius);
  Eigen::Vector2d m = Eigen::Vector2d::Constant(-std::numeric_limits<double>::infinity());
  for (const auto& p : polygon)
    m = m.cwiseMax(p);
  return m;
}

Outline outline(const Solid& solid, ViewAxis view) {
  Outline o;
  if (is_sphere(solid)) {
    o.circle = true;
    o.centre = project(view, solid.pose.translation());
    o.radius = solid.shape.radius;
    return o;
  }
  std::vector<Eigen::Vector2d> points;
  for (const Eigen::Vector3d& p : corners(solid))
    points.push_back(project(view, p));
  o.polygon = convex_hull(std::move(points));
  return o;
}

// Andrew's monotone chain.
std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> hull(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0)
      --k;
    hull[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i > 0; --i) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], p[i - 1]) <= 0)
      --k;
    hull[k++] = p[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

double lowest_z(const Solid& s) {
  if (is_sphere(s)) return s.pose.translation().z() - s.shape.radius;
  double z = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& p : corners(s))
    z = std::min(z, p.z());
  return z;
}

double highest_z(const Solid& s) {
  if (is_sphere(s)) return s.pose.translation().z() + s.shape.radius;
  double z = -std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& p : corners(s))
    z = std::max(z, p.z());
  return z;
}

}  // namespace pabt::executive::render
