#pragma once

// Internal to world/: urdfdom's parser with its errors collected (it reports them only through
// console_bridge, process-wide), for `RobotModel::load` and the visual geometry reader.

#include <string>

#include <Eigen/Geometry>

#include <urdf_model/model.h>
#include <urdf_world/types.h>

namespace pabt::world {

/// The model of the URDF text `xml`, or null; `errors` gets what urdfdom logged at error
/// level ("; "-separated; empty when it logged none). urdfdom may return a model and log
/// errors (it drops an element it cannot read): the caller decides what that means.
urdf::ModelInterfaceSharedPtr parse_urdf(const std::string& xml, std::string& errors);

/// A URDF `origin` (urdfdom's pose) as an isometry.
inline Eigen::Isometry3d to_isometry(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() =
      Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
  return t;
}

}  // namespace pabt::world
