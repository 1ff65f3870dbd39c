#pragma once

// A small FCL scene of static boxes and cylinders, queried with `world::Shape`s: the stand-in
// for the world's FCL scene in the planner tests and in bench/motion_bench.cpp. FCL stays in
// fcl_scene.cpp (collision.h alone costs seconds to compile).

#include <cstddef>
#include <memory>

#include <Eigen/Geometry>

#include "world/scene_spec.hpp"

namespace pabt::planner::testing {

class FclScene {
 public:
  FclScene();
  ~FclScene();
  FclScene(FclScene&&) noexcept;
  FclScene& operator=(FclScene&&) noexcept;

  /// Adds a static obstacle with its centre at `pose`.
  void add(const world::Shape& shape, const Eigen::Isometry3d& pose);
  void add_box(const Eigen::Vector3d& size, const Eigen::Vector3d& centre, double yaw = 0.0);
  std::size_t size() const;

  /// True when `shape` at `pose` overlaps an obstacle (fcl::collide).
  bool collides(const world::Shape& shape, const Eigen::Isometry3d& pose) const;
  /// The smallest distance from `shape` at `pose` to an obstacle (fcl::distance, a different
  /// algorithm from `collides`, for checking one with the other); 0 or less when they overlap.
  double distance(const world::Shape& shape, const Eigen::Isometry3d& pose) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The pose of a yawed upright body's centre.
inline Eigen::Isometry3d upright(const Eigen::Vector3d& centre, double yaw = 0.0) {
  Eigen::Isometry3d t(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  t.translation() = centre;
  return t;
}

}  // namespace pabt::planner::testing
