#pragma once

// The scene of a scenario at one simulated time, as solids to draw (`pabt render`): the world
// built from the scenario as `pabt run` builds it, advanced to the time with the robot idle,
// so that movers have moved and scheduled events have fired; what the robot's actions would
// have caused (and events triggered by facts they would make true) is not in it.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "executive/scenario.hpp"
#include "world/pose.hpp"
#include "world/scene_spec.hpp"

namespace pabt::world {
struct CollisionMesh;
}

namespace pabt::executive::render {

/// One convex piece of geometry, posed in the world frame (metres, z up).
struct Solid {
  world::Shape shape;  ///< for a mesh: its bounding box (unused: `mesh` is drawn)
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  /// When set, the solid is this mesh's convex hull, its vertices in the `pose` frame.
  std::shared_ptr<const world::CollisionMesh> mesh;
};

/// A named thing in the scene, drawn as the union of its solids.
struct Item {
  /// What it is, which is also its SVG class: "furniture", "region", "charger", "object",
  /// "mover", "link" (a robot link).
  std::string kind;
  std::string name;
  world::Color color;
  std::vector<Solid> solids;
  std::string note;  ///< added to the label ("held by arm", "waiting"); may be empty
  std::string arm;   ///< "link": the arm that moves it (empty for links rigid on the base)
};

/// The ball that holds every position the TCP of one arm can take from the base's current
/// pose, whatever its joints (`world::ArmModel::workspace_centre`, `workspace_radius`).
struct ReachEnvelope {
  std::string arm;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< world frame
  double radius = 0.0;                               ///< metres
  bool broken = false;
};

struct SceneSnapshot {
  std::string scenario;
  double time = 0.0;  ///< simulated seconds
  Eigen::Vector2d floor_min = Eigen::Vector2d::Zero();
  Eigen::Vector2d floor_max = Eigen::Vector2d::Zero();
  /// Furniture, regions, the charger, objects (those that exist at `time`), movers and the
  /// robot's links with geometry, in that order.
  std::vector<Item> items;
  /// Each mover's waypoints, by mover name (drawn as its path).
  std::vector<std::pair<std::string, std::vector<Eigen::Vector3d>>> mover_paths;
  std::string robot;
  world::Pose2 base;
  std::vector<ReachEnvelope> reach;  ///< one per arm, in the robot model's order
};

/// The scene of `scenario` at simulated time `time` (seconds, finite, >= 0). Throws
/// world::WorldError for a scene the world cannot build.
SceneSnapshot snapshot_at(const Scenario& scenario, double time);

}  // namespace pabt::executive::render
