#include "executive/reach_check.hpp"

#include <set>
#include <sstream>
#include <string>

#include "planner/manipulation/manipulation_context.hpp"
#include "world/simulation.hpp"

namespace pabt::executive {

namespace {

using planner::manipulation::ManipulationContext;

// The scene with its furniture and `keep` (an object to grasp) only: nothing else stands in
// the base's way, nothing moves, nothing is held.
world::SceneSpec furniture_and(const world::SceneSpec& spec, const std::string& keep) {
  world::SceneSpec out = spec;
  out.objects.clear();
  for (const world::ObjectSpec& o : spec.objects)
    if (o.name == keep) out.objects.push_back(o);
  out.movers.clear();
  out.events.clear();
  out.faults.clear();
  out.robot.initially_held.reset();
  return out;
}

planner::manipulation::DomainParams check_params() {
  planner::manipulation::DomainParams p;
  p.seed = 1;  // the same answer for a file whatever seed it is run with
  p.base_pose_tries = kReachCheckTries;
  return p;
}

bool some_arm_reaches(ManipulationContext& ctx, const std::string& place) {
  for (std::size_t a = 0; a < ctx.sim().robot().arms().size(); ++a)
    if (!ctx.binder().sample_base_poses(a, place, 1).poses.empty()) return true;
  return false;
}

bool object_reached(const world::SceneSpec& spec, const std::string& object) {
  world::Simulation sim(furniture_and(spec, object));
  ManipulationContext ctx(sim, check_params());
  return some_arm_reaches(ctx, object);
}

bool region_reached(const world::SceneSpec& spec, const world::RegionSpec& r) {
  world::Simulation sim(furniture_and(spec, ""));
  ManipulationContext ctx(sim, check_params());
  // The TCP 2 cm above the region's floor: within the tolerance at which a release may touch
  // the furniture it rests on (the support is then ignored, as a placement's is).
  const double z = r.min.z() + 0.02;
  const Eigen::Vector2d lo = r.min.head<2>(), hi = r.max.head<2>();
  const Eigen::Vector2d c = 0.5 * (lo + hi), q = 0.25 * (hi - lo);
  const Eigen::Vector2d points[] = {
      c, c + Eigen::Vector2d(q.x(), q.y()), c + Eigen::Vector2d(-q.x(), q.y()),
      c + Eigen::Vector2d(q.x(), -q.y()), c + Eigen::Vector2d(-q.x(), -q.y())};
  for (const Eigen::Vector2d& p : points) {
    planner::manipulation::Place place;
    place.kind = planner::manipulation::PlaceKind::Placement;
    place.entity = r.name;
    place.pose.translation() = Eigen::Vector3d(p.x(), p.y(), z);
    const std::string name = ctx.places().bind(place, r.name);
    if (some_arm_reaches(ctx, name)) return true;
  }
  return false;
}

std::string quoted(const std::string& s) {
  return "'" + s + "'";
}

}  // namespace

std::optional<world::SceneProblem> find_reach_problem(const Scenario& s) {
  const world::SceneSpec& spec = s.world;
  std::set<std::string> objects, regions;
  const auto is_object = [&](const std::string& n) {
    for (const world::ObjectSpec& o : spec.objects)
      if (o.name == n)
        return !(spec.robot.initially_held && spec.robot.initially_held->second == n);
    return false;
  };
  const auto find_region = [&](const std::string& n) -> const world::RegionSpec* {
    for (const world::RegionSpec& r : spec.regions)
      if (r.name == n) return &r;
    return nullptr;
  };
  std::vector<std::string> order;  // objects and regions in the order the goals name them
  for (const GoalSpec& g : s.goals) {
    if (!g.any_of.empty() || g.literal.negated) continue;  // may hold without reaching these
    const planner::Literal& l = g.literal;
    if (l.predicate != "in_region" && l.predicate != "holding" && l.predicate != "reachable")
      continue;
    for (const std::string& a : l.args)
      if ((is_object(a) || find_region(a) != nullptr) &&
          !(objects.contains(a) || regions.contains(a))) {
        (is_object(a) ? objects : regions).insert(a);
        order.push_back(a);
      }
  }
  std::ostringstream range;
  const planner::manipulation::DomainParams p = check_params();
  range << p.base_goal_min_radius << "-" << p.base_goal_max_radius << " m";
  for (const std::string& name : order) {
    if (objects.contains(name)) {
      if (object_reached(spec, name)) continue;
      return world::SceneProblem{
          name, "object " + quoted(name) + " is out of reach: no collision-free base pose " +
                    range.str() + " from it (" + std::to_string(kReachCheckTries) +
                    " tried) from which an arm grasps it"};
    }
    if (region_reached(spec, *find_region(name))) continue;
    return world::SceneProblem{
        name, "region " + quoted(name) + " is out of reach: no collision-free base pose " +
                  range.str() + " from its centre or four points around it (" +
                  std::to_string(kReachCheckTries) + " tried each) from which an arm reaches it"};
  }
  return std::nullopt;
}

}  // namespace pabt::executive
