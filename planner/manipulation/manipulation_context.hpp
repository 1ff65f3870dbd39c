#pragma once

// The manipulation domain's shared state, as a thin owner of its parts: the simulation, the
// tunables, one seeded generator and the bound places, and the owners that plan and check
// (OMPL's split of state validity from planners): the planning-work meter, the whole-robot
// validity checks, the route book, the reach planner and the route binder. Predicates and
// actions are given this one object; each asks the part it needs.

#include <cstddef>
#include <optional>
#include <random>
#include <string_view>

#include <Eigen/Geometry>

#include "planner/manipulation/battery_monitor.hpp"
#include "planner/manipulation/domain_params.hpp"
#include "planner/manipulation/places.hpp"
#include "planner/manipulation/planning_meter.hpp"
#include "planner/manipulation/query_seeds.hpp"
#include "planner/manipulation/reach_planner.hpp"
#include "planner/manipulation/robot_checker.hpp"
#include "planner/manipulation/route_binder.hpp"
#include "planner/manipulation/route_book.hpp"
#include "world/collision_scene.hpp"
#include "world/simulation.hpp"

namespace pabt::planner::manipulation {

/// What the manipulation domain's predicates and actions share. The parts are built in the
/// order they depend on each other (checker, routes, reach, binder) and live as long as the
/// context. Single threaded, like the executive.
class ManipulationContext {
 public:
  ManipulationContext(world::Simulation& sim, DomainParams params);

  /// The domain's tick: the world moves by `dt` seconds, then the monitors read it.
  void advance(double dt);

  world::Simulation& sim() { return sim_; }
  const world::Simulation& sim() const { return sim_; }
  const DomainParams& params() const { return params_; }
  std::mt19937_64& rng() { return rng_; }
  PlaceRegistry& places() { return places_; }
  const PlaceRegistry& places() const { return places_; }
  /// `battery_ok`'s state, updated by `advance`.
  const BatteryMonitor& battery() const { return battery_; }
  /// The planning-work meter: `PlanningMeter::Scope`s opened on it make queries planning.
  PlanningMeter& meter() { return meter_; }
  MotionStats& stats() { return meter_.stats(); }
  const MotionStats& stats() const { return meter_.stats(); }
  /// The whole-robot validity checks, and the robot's travel configuration.
  RobotChecker& checker() { return checker_; }
  const RobotChecker& checker() const { return checker_; }
  /// The routes bound to places, their planning and what stands on them.
  RouteBook& routes() { return routes_; }
  const RouteBook& routes() const { return routes_; }
  /// IK, grasps, releases, reach tests and arm paths.
  ReachPlanner& reach() { return reach_; }
  const ReachPlanner& reach() const { return reach_; }
  /// Base goals sampled for reaching a place, and the routes bound to them.
  RouteBinder& binder() { return binder_; }

  std::optional<std::size_t> arm_index(std::string_view arm) const;
  /// The world point a place stands for now (an object's centre, a region's centre at its
  /// floor, a placement's centre, the charger on the floor); nullopt for an unknown place or a
  /// removed object.
  std::optional<Eigen::Vector3d> place_point(std::string_view place) const;
  /// True for names of objects, regions, the charger or bound places.
  bool is_place(std::string_view place) const;
  /// The bodies a place stands for (its object, or the region or furniture of a bound
  /// place): reaching the place may touch them, so routes to it and sweeps of them ignore them.
  world::IgnoreSet place_bodies(std::string_view place) const;

 private:
  world::Simulation& sim_;
  DomainParams params_;
  std::mt19937_64 rng_;
  PlaceRegistry places_;
  BatteryMonitor battery_;
  PlanningMeter meter_;
  QuerySeeds query_seeds_;
  RobotChecker checker_;
  RouteBook routes_;
  ReachPlanner reach_;
  RouteBinder binder_;
};

}  // namespace pabt::planner::manipulation
