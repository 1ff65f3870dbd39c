#include "world/default_tuck.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>

#include "world/mesh_loader.hpp"

namespace pabt::world {

namespace {

constexpr int kSamples = 3000;
constexpr double kFloorClearance = 0.01;  // metres: above the floor, not resting on it
constexpr std::array<double, 4> kDescentSteps{0.2, 0.1, 0.05, 0.02};  // radians (metres)

// The largest planar distance of the arm's collision geometry from the base's origin, or
// infinity when a part of it dips below the floor clearance.
double planar_radius(const RobotModel& robot, const ArmJoints& q, std::size_t arm,
                     std::vector<Eigen::Isometry3d>& links) {
  robot.fk_all(Pose2{0.0, 0.0, 0.0}, q, links);
  double radius = 0.0;
  bool below = false;
  const auto reach = [&](const Eigen::Vector3d& p) {
    radius = std::max(radius, p.head<2>().norm());
    below = below || p.z() < kFloorClearance;
  };
  for (std::size_t i = 0; i < robot.links().size() && i < links.size(); ++i) {
    if (robot.links()[i].arm != static_cast<int>(arm))
      continue;  // rigid on the base or another arm
    for (const LinkCollision& c : robot.links()[i].collisions) {
      if (c.mesh != nullptr) {
        for (const Eigen::Vector3d& v : c.mesh->hull_vertices)
          reach(links[i] * c.origin * v);
        continue;
      }
      const Eigen::Isometry3d frame = links[i] * c.shape_pose();
      const Eigen::Vector3d half = 0.5 * c.shape.size;
      for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d s{corner & 1 ? 1.0 : -1.0, corner & 2 ? 1.0 : -1.0,
                                corner & 4 ? 1.0 : -1.0};
        reach(frame * half.cwiseProduct(s));
      }
    }
  }
  return below ? std::numeric_limits<double>::infinity() : radius;
}

}  // namespace

std::vector<double> default_tuck(const RobotModel& robot, std::size_t arm, const ArmJoints& q,
                                 const SelfCollides& self_collides) {
  const ArmModel& model = robot.arm(arm);
  std::vector<Eigen::Isometry3d> links;
  ArmJoints trial = q;
  const auto cost = [&](const std::vector<double>& joints) {
    trial[arm] = joints;
    const double r = planar_radius(robot, trial, arm, links);
    if (!std::isfinite(r) || self_collides(trial)) return std::numeric_limits<double>::infinity();
    return r;
  };
  std::vector<double> best = robot.clamp(arm, std::vector<double>(model.dof(), 0.0));
  double best_cost = cost(best);
  std::mt19937_64 rng(1);
  std::vector<double> sample(model.dof());
  for (int s = 0; s < kSamples; ++s) {
    for (std::size_t j = 0; j < model.dof(); ++j) {
      std::uniform_real_distribution<double> in(model.joints[j].lower, model.joints[j].upper);
      sample[j] = in(rng);
    }
    if (const double c = cost(sample); c < best_cost) {
      best_cost = c;
      best = sample;
    }
  }
  if (!std::isfinite(best_cost)) return robot.clamp(arm, std::vector<double>(model.dof(), 0.0));
  for (const double step : kDescentSteps) {
    for (bool improved = true; improved;) {
      improved = false;
      for (std::size_t j = 0; j < model.dof(); ++j) {
        for (const double d : {step, -step}) {
          std::vector<double> next = best;
          next[j] = std::clamp(next[j] + d, model.joints[j].lower, model.joints[j].upper);
          if (const double c = cost(next); c < best_cost - 1e-6) {
            best_cost = c;
            best = std::move(next);
            improved = true;
          }
        }
      }
    }
  }
  return best;
}

ArmJoints start_joints(const RobotModel& robot,
                       const std::vector<std::pair<std::string, std::vector<double>>>& arm_start,
                       const SelfCollides& self_collides) {
  ArmJoints q = robot.zero_joints();
  std::vector<bool> given(q.size(), false);
  for (const auto& [arm, values] : arm_start) {
    const auto a = robot.find_arm(arm);  // an unknown name is the validation's to report
    if (!a) continue;
    q[*a] = robot.clamp(*a, values);
    given[*a] = true;
  }
  for (std::size_t a = 0; a < q.size(); ++a)
    if (!given[a]) q[a] = default_tuck(robot, a, q, self_collides);
  return q;
}

}  // namespace pabt::world
