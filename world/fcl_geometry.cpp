#include "world/fcl_geometry.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>

#include "world/mesh_loader.hpp"
#include "world/world_error.hpp"

namespace pabt::world {
namespace {

std::shared_ptr<fcl::CollisionGeometryd> make_primitive(const Shape& s) {
  switch (s.type) {
    case ShapeType::Box:
      return std::make_shared<fcl::Boxd>(s.size);
    case ShapeType::Sphere:
      return std::make_shared<fcl::Sphered>(s.radius);
    case ShapeType::Cylinder:
      return std::make_shared<fcl::Cylinderd>(s.radius, s.length);
  }
  throw WorldError("collision scene: unknown shape type");
}

std::shared_ptr<fcl::CollisionGeometryd> make_hull(const CollisionMesh& mesh) {
  auto vertices = std::make_shared<std::vector<fcl::Vector3d>>(mesh.hull_vertices.begin(),
                                                               mesh.hull_vertices.end());
  auto faces = std::make_shared<std::vector<int>>(mesh.hull_faces);
  return std::make_shared<fcl::Convexd>(vertices, mesh.hull_face_count, faces);
}

// OBBRSS: tight oriented boxes for collision and swept spheres for distance, the BV that FCL
// (and MoveIt's FCL plugin) use for meshes.
std::shared_ptr<fcl::CollisionGeometryd> make_triangles(const CollisionMesh& mesh) {
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles)
    triangles.emplace_back(t[0], t[1], t[2]);
  const std::vector<fcl::Vector3d> vertices(mesh.vertices.begin(), mesh.vertices.end());
  model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
  model->addSubModel(vertices, triangles);
  model->endModel();
  model->computeLocalAABB();
  return model;
}

}  // namespace

std::shared_ptr<fcl::CollisionGeometryd> make_fcl_geometry(const ShapePart& part) {
  if (!part.mesh) return make_primitive(part.shape);
  return part.mesh->collides_as_hull ? make_hull(*part.mesh) : make_triangles(*part.mesh);
}

void append_bounding_points(const fcl::CollisionObjectd& object,
                            std::vector<Eigen::Vector3d>& out) {
  const fcl::Transform3d& pose = object.getTransform();
  const fcl::CollisionGeometryd& g = *object.collisionGeometry();
  const auto corners = [&](const Eigen::Vector3d& half) {
    for (const double x : {-1.0, 1.0})
      for (const double y : {-1.0, 1.0})
        for (const double z : {-1.0, 1.0})
          out.push_back(pose * Eigen::Vector3d(x * half.x(), y * half.y(), z * half.z()));
  };
  switch (g.getNodeType()) {
    case fcl::GEOM_BOX:
      corners(0.5 * static_cast<const fcl::Boxd&>(g).side);
      return;
    case fcl::GEOM_SPHERE:
      corners(Eigen::Vector3d::Constant(static_cast<const fcl::Sphered&>(g).radius));
      return;
    case fcl::GEOM_CYLINDER: {
      // A regular octagonal prism whose sides touch the cylinder (FCL's axis is z).
      const auto& c = static_cast<const fcl::Cylinderd&>(g);
      constexpr int kSides = 8;
      const double r = c.radius / std::cos(std::numbers::pi / kSides);
      for (int k = 0; k < kSides; ++k) {
        const double a = 2.0 * std::numbers::pi * k / kSides;
        for (const double z : {-0.5 * c.lz, 0.5 * c.lz})
          out.push_back(pose * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), z));
      }
      return;
    }
    case fcl::GEOM_CONVEX:
      for (const fcl::Vector3d& v : static_cast<const fcl::Convexd&>(g).getVertices())
        out.push_back(pose * v);
      return;
    case fcl::BV_OBBRSS: {
      const auto& m = static_cast<const fcl::BVHModel<fcl::OBBRSSd>&>(g);
      for (int i = 0; i < m.num_vertices; ++i)
        out.push_back(pose * m.vertices[i]);
      return;
    }
    default: {
      const fcl::AABBd& box = object.getAABB();  // in the frame the object is placed in
      for (const double x : {box.min_.x(), box.max_.x()})
        for (const double y : {box.min_.y(), box.max_.y()})
          for (const double z : {box.min_.z(), box.max_.z()})
            out.emplace_back(x, y, z);
    }
  }
}

}  // namespace pabt::world
