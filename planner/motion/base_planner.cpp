#include "planner/motion/base_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>

#include "planner/motion/ompl_query.hpp"
#include "planner/sampling/random.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace pabt::planner {
namespace {

using detail::Clock;
using world::Pose2;

// Goal samples are drawn this far inside the region's boundaries so that rounding never puts
// a sampled goal (which the planner takes as reached) a hair outside the region.
constexpr double kInset = 1e-6;

// OMPL's SO(2) is [-π, π) while Pose2's headings are in (-π, π]: a heading of exactly π is
// out of OMPL's bounds (and a start or goal out of bounds makes RRTConnect wait out its whole
// budget), so the two conventions are converted at this boundary and nowhere else.
Pose2 to_pose(const ob::State* s) {
  const auto* se2 = s->as<ob::SE2StateSpace::StateType>();
  return {se2->getX(), se2->getY(), world::wrap_angle(se2->getYaw())};
}

void assign(ob::State* s, const Pose2& p) {
  auto* se2 = s->as<ob::SE2StateSpace::StateType>();
  const double yaw = world::wrap_angle(p.theta);
  se2->setXY(p.x, p.y);
  se2->setYaw(yaw >= M_PI ? -M_PI : yaw);
}

std::string describe(const Pose2& p) {
  std::ostringstream out;
  out.precision(3);
  out << "(" << p.x << ", " << p.y << ", " << p.theta << ")";
  return out.str();
}

/// How far a pose is from the region: 0 inside, growing with the distance outside and with the
/// heading error beyond the tolerance (weighted 0.5, as SE2StateSpace weighs headings).
double distance_to(const BaseGoalRegion& region, const Pose2& p) {
  const double dx = region.center.x() - p.x, dy = region.center.y() - p.y;
  const double d = std::hypot(dx, dy);
  double gap = std::max(0.0, d - region.radius) + std::max(0.0, region.min_radius - d);
  if (region.face_center && d > 1e-9) {
    const double error = std::abs(world::wrap_angle(p.theta - std::atan2(dy, dx)));
    gap += 0.5 * std::max(0.0, error - region.heading_tolerance);
  }
  return gap;
}

Pose2 sample_in(const BaseGoalRegion& region, std::mt19937_64& rng) {
  // Uniform over the annulus' area, not its radius, so goals do not crowd the inner edge.
  const double r_in = region.min_radius + kInset, r_out = region.radius - kInset;
  const double r = std::sqrt(uniform(rng, r_in * r_in, r_out * r_out));
  const double a = uniform(rng, -M_PI, M_PI);
  Pose2 p{region.center.x() + r * std::cos(a), region.center.y() + r * std::sin(a), 0.0};
  const double tol = std::max(0.0, region.heading_tolerance - kInset);
  p.theta = region.face_center ? world::wrap_angle(a + M_PI + uniform(rng, -tol, tol))
                               : uniform(rng, -M_PI, M_PI);
  return p;
}

/// The region as an OMPL goal: the planner roots its goal tree at poses drawn from it.
class RegionGoal final : public ob::GoalSampleableRegion {
 public:
  RegionGoal(const ob::SpaceInformationPtr& si, const BaseGoalRegion& region, std::uint64_t seed)
      : ob::GoalSampleableRegion(si), region_(region), rng_(seed) {
    setThreshold(1e-9);
  }
  double distanceGoal(const ob::State* s) const override {
    return distance_to(region_, to_pose(s));
  }
  void sampleGoal(ob::State* s) const override { assign(s, sample_in(region_, rng_)); }
  unsigned int maxSampleCount() const override { return std::numeric_limits<unsigned>::max(); }
  Pose2 draw() const { return sample_in(region_, rng_); }

 private:
  BaseGoalRegion region_;
  mutable std::mt19937_64 rng_;  // OMPL's goal interface is const; sampling advances it
};

/// One query's OMPL objects: SE(2) over the bounds, the counting validity checker.
struct BaseSetup {
  std::shared_ptr<ob::SE2StateSpace> space = std::make_shared<ob::SE2StateSpace>();
  og::SimpleSetup setup{space};

  BaseSetup(const PlanarBounds& bounds, const BaseValidity& is_valid, const PlanOptions& options,
            std::size_t& calls) {
    ob::RealVectorBounds b(2);
    b.setLow(0, bounds.min.x());
    b.setLow(1, bounds.min.y());
    b.setHigh(0, bounds.max.x());
    b.setHigh(1, bounds.max.y());
    space->setBounds(b);
    const auto si = setup.getSpaceInformation();
    setup.setStateValidityChecker(std::make_shared<detail::CountingChecker>(
        si, [&is_valid](const ob::State* st) { return is_valid(to_pose(st)); }, calls));
    // OMPL's resolution is a fraction of the space's extent, which for SE(2) adds half a turn
    // to the diagonal: so the translation between two checks stays below `resolution`.
    si->setStateValidityCheckingResolution(
        std::min(1.0, options.resolution / space->getMaximumExtent()));
  }

  ob::ScopedState<> state(const Pose2& p) const {
    ob::ScopedState<> s(space);
    assign(s.get(), p);
    return s;
  }
};

std::string problem_with(const PlanarBounds& bounds, const BaseValidity& is_valid,
                         const PlanOptions& options) {
  if (!bounds.valid()) return "the planar bounds are empty";
  if (!is_valid) return "no validity callback was given";
  return detail::problem_with(options);
}

/// Checks the start: empty when it is in bounds and valid, else why not.
std::string problem_with_start(const Pose2& start, const PlanarBounds& bounds,
                               const BaseValidity& is_valid, std::size_t& calls) {
  if (!bounds.contains(start)) return "the start pose " + describe(start) + " is out of bounds";
  ++calls;
  if (!is_valid(start)) return "the start pose " + describe(start) + " is in collision";
  return {};
}

// `plan` by reference: its `states_checked` is the counter the setup's checker increments.
BasePlan solve(BaseSetup& s, BasePlan& plan, const PlanOptions& options,
               Clock::time_point started) {
  const auto outcome = detail::solve_within_budget(s.setup, options, started, plan.states_checked);
  return detail::finish(std::move(plan), outcome, started, [&](std::vector<Pose2>& path) {
    for (const ob::State* st : s.setup.getSolutionPath().getStates())
      path.push_back(to_pose(st));
  });
}

}  // namespace

bool BaseGoalRegion::contains(const world::Pose2& p) const {
  return distance_to(*this, p) <= 1e-9;
}

BasePlan plan_base_path(const world::Pose2& start, const world::Pose2& goal,
                        const PlanarBounds& bounds, const BaseValidity& is_valid,
                        const PlanOptions& options) {
  const auto started = Clock::now();
  BasePlan plan;
  if (auto why = problem_with(bounds, is_valid, options); !why.empty()) {
    return detail::failed(std::move(plan), PlanFailure::InvalidRequest, why, started);
  }
  if (auto why = problem_with_start(start, bounds, is_valid, plan.states_checked); !why.empty()) {
    return detail::failed(std::move(plan), PlanFailure::StartInvalid, why, started);
  }
  if (!bounds.contains(goal)) {
    return detail::failed(std::move(plan), PlanFailure::GoalInvalid,
                          "the goal pose " + describe(goal) + " is out of bounds", started);
  }
  ++plan.states_checked;
  if (!is_valid(goal)) {
    return detail::failed(std::move(plan), PlanFailure::GoalInvalid,
                          "the goal pose " + describe(goal) + " is in collision", started);
  }

  const detail::SeededOmplSession session(options.seed);
  BaseSetup s(bounds, is_valid, options, plan.states_checked);
  s.setup.setStartAndGoalStates(s.state(start), s.state(goal));
  return solve(s, plan, options, started);
}

BasePlan plan_base_path_to_region(const world::Pose2& start, const BaseGoalRegion& region,
                                  const PlanarBounds& bounds, const BaseValidity& is_valid,
                                  const PlanOptions& options) {
  const auto started = Clock::now();
  BasePlan plan;
  std::string why = problem_with(bounds, is_valid, options);
  if (why.empty() && !(region.min_radius >= 0.0 && region.radius > region.min_radius + 4 * kInset &&
                       std::isfinite(region.radius) && region.center.allFinite())) {
    why = "the goal region needs 0 <= min_radius < radius";
  }
  if (why.empty() && !(region.heading_tolerance >= 0.0)) why = "the heading tolerance is negative";
  if (why.empty() && region.goal_checks < 1) why = "goal_checks must be at least 1";
  if (!why.empty())
    return detail::failed(std::move(plan), PlanFailure::InvalidRequest, why, started);
  if (auto bad = problem_with_start(start, bounds, is_valid, plan.states_checked); !bad.empty()) {
    return detail::failed(std::move(plan), PlanFailure::StartInvalid, bad, started);
  }
  if (region.contains(start)) {  // already there: nothing to plan
    plan.success = true;
    plan.path = {start};
    plan.planning_time = detail::seconds_since(started);
    return plan;
  }

  const detail::SeededOmplSession session(options.seed);
  BaseSetup s(bounds, is_valid, options, plan.states_checked);
  const auto goal = std::make_shared<RegionGoal>(s.setup.getSpaceInformation(), region,
                                                 std::uint64_t{options.seed} ^ 0x9e3779b97f4a7c15);
  // Fail at once when the region has no valid pose we can find, rather than after the budget.
  bool reachable_goal = false;
  for (int i = 0; i < region.goal_checks && !reachable_goal; ++i) {
    const Pose2 p = goal->draw();
    if (!bounds.contains(p)) continue;
    ++plan.states_checked;
    reachable_goal = is_valid(p);
  }
  if (!reachable_goal) {
    std::ostringstream out;
    out << "none of " << region.goal_checks << " poses drawn from the goal region around ("
        << region.center.x() << ", " << region.center.y() << ") is in bounds and collision-free";
    return detail::failed(std::move(plan), PlanFailure::GoalInvalid, out.str(), started);
  }
  s.setup.setStartState(s.state(start));
  s.setup.setGoal(goal);
  return solve(s, plan, options, started);
}

}  // namespace pabt::planner
