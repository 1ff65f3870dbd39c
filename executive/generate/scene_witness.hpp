#pragma once

// The feasibility witness of a generated scene: every ReachClaim and CutClaim of the scene
// (scene.hpp) is checked against the scene's geometry, and the proof is written into
// `Scene::witness` for the file's comment block.
//
// Routes: an 8-connected search on a 5 cm grid of the floor in which every cell whose centre
// lies within the base's clearance (0.36 m: the half-diagonal of the 0.5 m square base, so the
// robot fits at any heading) of furniture, of an object standing on the floor, of a wall of
// the floor or of an extra disc is blocked. A route on this grid is a route the robot can
// drive, whatever its heading; the converse does not hold (the grid is conservative).
// Reach: from a base pose on such a route 0.45–0.75 m from the target, facing it, the URDF
// arm's top-down IK (planner::solve_ik over world::RobotModel's forward kinematics) reaches
// the target and a point 0.08 m above it (the pre-grasp), and no joint of the arm's chain
// lies inside furniture. The arm's links are not swept against furniture: the planner's own
// checks are finer, and a claim that holds here may still be refuted there (the benchmark
// then says so).

#include <filesystem>
#include <string>

#include "executive/generate/scene.hpp"

namespace pabt::generate {

/// The robot's clearance the route grid keeps (metres).
inline constexpr double kBaseClearance = 0.36;

/// Checks the scene's claims with the robot read from `urdf` (the file `Scene::urdf` names,
/// resolved). Returns an empty string and fills `scene.witness` when every claim holds, else
/// the first claim that does not, and why.
std::string check_witness(Scene& scene, const std::filesystem::path& urdf);

}  // namespace pabt::generate
