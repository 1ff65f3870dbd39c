#include "planner/sampling/base_pose_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "planner/sampling/random.hpp"

namespace pabt::planner {

Samples<BasePoseSample> sample_base_poses(const Eigen::Vector3d& target,
                                          const BaseValidity& base_free, const ReachIk& reach,
                                          std::mt19937_64& rng, const BasePoseOptions& options) {
  Samples<BasePoseSample> out;
  if (!(options.min_radius >= 0.0 && options.min_radius <= options.max_radius) ||
      !target.allFinite()) {
    out.failure_reason = "the annulus needs 0 <= min_radius <= max_radius and a finite target";
    return out;
  }
  if (!base_free || !reach) {
    out.failure_reason = "the base and reach callbacks are both needed";
    return out;
  }

  std::size_t out_of_bounds = 0, in_collision = 0, unreachable = 0;
  const double r2_min = options.min_radius * options.min_radius;
  const double r2_max = options.max_radius * options.max_radius;
  const double near_direction =
      options.prefer_near
          ? std::atan2(options.prefer_near->y - target.y(), options.prefer_near->x - target.x())
          : 0.0;
  while (out.values.size() < options.count && out.tries < options.max_tries) {
    ++out.tries;
    // Uniform over the annulus' area; `a` is the direction from the target to the base.
    const double r = std::sqrt(uniform(rng, r2_min, r2_max));
    const bool near_side =
        options.prefer_near && static_cast<double>(out.tries) <=
                                   options.near_side_share * static_cast<double>(options.max_tries);
    const double a = near_side ? near_direction + uniform(rng, -0.5 * M_PI, 0.5 * M_PI)
                               : uniform(rng, -M_PI, M_PI);
    const double jitter = uniform(rng, -options.heading_jitter, options.heading_jitter);
    const world::Pose2 base{target.x() + r * std::cos(a), target.y() + r * std::sin(a),
                            world::wrap_angle(a + M_PI + jitter)};
    if (options.bounds && !options.bounds->contains(base)) {
      ++out_of_bounds;
      continue;
    }
    if (!base_free(base)) {
      ++in_collision;
      continue;
    }
    std::optional<std::vector<double>> q = reach(base, target);
    if (!q) {
      ++unreachable;
      continue;
    }
    out.values.push_back({base, std::move(*q)});
  }
  if (options.prefer_near) {
    const world::Pose2 from = *options.prefer_near;
    std::stable_sort(out.values.begin(), out.values.end(),
                     [&](const BasePoseSample& x, const BasePoseSample& y) {
                       return world::planar_distance(x.base, from) <
                              world::planar_distance(y.base, from);
                     });
  }
  if (out.values.empty()) {
    std::ostringstream why;
    why.precision(3);
    why << "no base pose within [" << options.min_radius << ", " << options.max_radius << "] m of ("
        << target.x() << ", " << target.y() << ", " << target.z() << ") reaches it after "
        << out.tries << " tries (" << out_of_bounds << " out of bounds, " << in_collision
        << " in collision, " << unreachable << " out of the arm's reach)";
    out.failure_reason = why.str();
  }
  return out;
}

}  // namespace pabt::planner
