#include "fcl_scene.hpp"

#include <algorithm>
#include <limits>
#include <vector>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

namespace pabt::planner::testing {
namespace {

std::shared_ptr<fcl::CollisionGeometryd> geometry_of(const world::Shape& shape) {
  switch (shape.type) {
    case world::ShapeType::Box:
      return std::make_shared<fcl::Boxd>(shape.size);
    case world::ShapeType::Sphere:
      return std::make_shared<fcl::Sphered>(shape.radius);
    case world::ShapeType::Cylinder:
      return std::make_shared<fcl::Cylinderd>(shape.radius, shape.length);
  }
  return nullptr;
}

fcl::Transform3d transform_of(const Eigen::Isometry3d& pose) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() = pose.linear();
  t.translation() = pose.translation();
  return t;
}

}  // namespace

struct FclScene::Impl {
  std::vector<fcl::CollisionObjectd> obstacles;
};

FclScene::FclScene() : impl_(std::make_unique<Impl>()) {}
FclScene::~FclScene() = default;
FclScene::FclScene(FclScene&&) noexcept = default;
FclScene& FclScene::operator=(FclScene&&) noexcept = default;

void FclScene::add(const world::Shape& shape, const Eigen::Isometry3d& pose) {
  impl_->obstacles.emplace_back(geometry_of(shape), transform_of(pose));
  impl_->obstacles.back().computeAABB();
}

void FclScene::add_box(const Eigen::Vector3d& size, const Eigen::Vector3d& centre, double yaw) {
  add(world::Shape::box(size.x(), size.y(), size.z()), upright(centre, yaw));
}

std::size_t FclScene::size() const {
  return impl_->obstacles.size();
}

bool FclScene::collides(const world::Shape& shape, const Eigen::Isometry3d& pose) const {
  fcl::CollisionObjectd probe(geometry_of(shape), transform_of(pose));
  probe.computeAABB();
  const fcl::CollisionRequestd request;
  for (const fcl::CollisionObjectd& obstacle : impl_->obstacles) {
    if (!probe.getAABB().overlap(obstacle.getAABB())) continue;  // what a broadphase does
    fcl::CollisionResultd result;
    if (fcl::collide(&probe, &obstacle, request, result) > 0) return true;
  }
  return false;
}

double FclScene::distance(const world::Shape& shape, const Eigen::Isometry3d& pose) const {
  fcl::CollisionObjectd probe(geometry_of(shape), transform_of(pose));
  double nearest = std::numeric_limits<double>::infinity();
  const fcl::DistanceRequestd request;
  for (const fcl::CollisionObjectd& obstacle : impl_->obstacles) {
    fcl::DistanceResultd result;
    fcl::distance(&probe, &obstacle, request, result);
    nearest = std::min(nearest, result.min_distance);
  }
  return nearest;
}

}  // namespace pabt::planner::testing
