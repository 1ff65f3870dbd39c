#pragma once

// Internal to world/: urdfdom's parser with its errors collected (it reports them only through
// console_bridge, process-wide), for `RobotModel::load` and the visual geometry reader.

#include <string>

#include <urdf_model/model.h>
#include <urdf_world/types.h>

namespace pabt::world {

/// The model of the URDF text `xml`, or null; `errors` gets what urdfdom logged at error
/// level ("; "-separated; empty when it logged none). urdfdom may return a model and log
/// errors (it drops an element it cannot read): the caller decides what that means.
urdf::ModelInterfaceSharedPtr parse_urdf(const std::string& xml, std::string& errors);

}  // namespace pabt::world
