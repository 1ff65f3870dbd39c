#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "planner/motion/callbacks.hpp"
#include "planner/motion/planar_bounds.hpp"
#include "planner/sampling/sample_set.hpp"
#include "world/pose.hpp"

namespace pabt::planner {

/// Joint positions with which the arm, on a base at `base`, reaches `target` (world frame), or
/// nothing. The planner wires it to `solve_ik` over the arm's FK composed with the base pose,
/// with whatever approach axis the grasp or placement needs.
using ReachIk = std::function<std::optional<std::vector<double>>(const world::Pose2& base,
                                                                 const Eigen::Vector3d& target)>;

struct BasePoseOptions {
  double min_radius = 0.35;  ///< metres between the base's centre and the target, at least
  double max_radius = 0.85;  ///< ... and at most (the arm's reach)
  /// The base faces the target (its x axis points at it) up to a uniform error in
  /// [-heading_jitter, heading_jitter], radians: arms mounted off-centre need some.
  double heading_jitter = 0.0;
  std::optional<PlanarBounds> bounds{};  ///< base poses outside are rejected without a check
  /// Rank the samples found by their planar distance to this pose (the robot's current pose),
  /// nearest first: a shorter drive. Without it, samples come in the order found.
  std::optional<world::Pose2> prefer_near{};
  /// With `prefer_near`: the share of the tries, the first ones, that draw only directions
  /// within 90 degrees of the one from the target to `prefer_near`: poses on the robot's side
  /// of the target, so that the drive there need not pass the target (a blocker in a doorway)
  /// to reach its far side. The other tries draw from the whole annulus; 0: all of them do.
  double near_side_share = 0.0;
  std::size_t count = 1;        ///< how many base poses to return
  std::size_t max_tries = 100;  ///< candidates drawn at most
};

/// A base pose from which the arm reaches the target, with the arm configuration that does.
struct BasePoseSample {
  world::Pose2 base;
  std::vector<double> q;
};

/// Base poses from which the arm reaches `target`: HBF-style, guided backward from the goal.
///
/// Only poses that can satisfy the precondition that led here ("the arm reaches X") are drawn:
/// uniformly over the annulus [min_radius, max_radius] around the target's x-y, facing it.
/// Each candidate must be in bounds, then free (`base_free`, cheap, checked first), then
/// reachable (`reach`, the IK). Returns up to `options.count` of them, ranked as
/// `prefer_near` says, with the IK solution of each; fails after `max_tries` with the
/// rejections counted in the reason. Draws only from `rng`.
Samples<BasePoseSample> sample_base_poses(const Eigen::Vector3d& target,
                                          const BaseValidity& base_free, const ReachIk& reach,
                                          std::mt19937_64& rng,
                                          const BasePoseOptions& options = {});

}  // namespace pabt::planner
