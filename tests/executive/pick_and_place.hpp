#pragma once

// A small scene built in code that the run-loop tests share: one arm, one cube, one region.

#include <optional>
#include <string>

#include "executive/scenario.hpp"

namespace pabt::executive::testing {

/// The cube at (1.2, 0.4) on the floor, the goal `in_region(cube, zone)` across the room.
inline Scenario pick_and_place() {
  Scenario s;
  s.name = "pick_and_place";
  s.file = "pick_and_place.yaml";
  s.world.base_dir = std::string(PABT_SOURCE_DIR) + "/scenarios";
  s.world.robot.urdf = "robots/single_arm.urdf";
  s.world.robot.arm_start = {{"arm", {0.0, -1.2, 2.4, 0.3}}};
  world::ObjectSpec cube;
  cube.name = "cube";
  cube.shape = world::Shape::box(0.05, 0.05, 0.05);
  cube.position = {1.2, 0.4, 0.025};
  s.world.objects.push_back(cube);
  s.world.regions.push_back({"zone", {-1.5, -1.5, 0.0}, {-0.9, -0.9, 0.3}});
  s.goals.push_back({planner::parse_literal("in_region(cube, zone)"), std::nullopt, {}});
  s.limits.max_sim_time = 60;
  return s;
}

}  // namespace pabt::executive::testing
