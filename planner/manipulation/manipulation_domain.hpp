#pragma once

#include <string>
#include <vector>

#include "planner/domain.hpp"
#include "planner/manipulation/manipulation_context.hpp"

namespace pabt::planner::manipulation {

/// A predicate of the built-in domain, with its parameter types as scenario files see them:
/// "arm", "object", "region", "place" (an object, a region, the charger or a bound place).
struct PredicateInfo {
  std::string name;
  std::vector<std::string> param_types;
  std::string doc;
};

/// The predicates of the manipulation domain (docs/domain.md):
///
/// | predicate | holds when |
/// |---|---|
/// | `holding(arm, object)` | the arm's gripper holds the object (the world's grasp constraint) |
/// | `hand_empty(arm)` | the arm's gripper holds nothing |
/// | `in_region(object, region)` | the object rests (not held) with its centre in the region |
/// | `reachable(arm, place)` | the arm, not broken, reaches the place from where the base is |
/// | `robot_at(place)` | the base is at a bound base pose, on the charger, or in a region |
/// | `path_clear(place)` | no object or mover stands on what is left of the route to the place |
/// | `room_for(object, place)` | no other object rests where the object goes at the placement |
/// | `battery_ok` | the battery is above the low threshold; once it dropped below, until full |
/// | `arm_ok(arm)` | the arm is not broken |
/// | `absent(object)` | the object is not in the world (removed by someone else) |
std::vector<PredicateInfo> manipulation_vocabulary();

/// The names of the domain's action templates (those `make_manipulation_domain` adds), for
/// checking the actions a scenario's faults and expectations name before a domain exists.
std::vector<std::string> manipulation_action_names();

// A table, one row per line: clang-format would reflow it.
// clang-format off
/// The built-in manipulation domain over `ctx` (which must outlive it): the predicates above,
/// bound to the simulation, and the action templates
///
/// | template | achieves | needs |
/// |---|---|---|
/// | `MoveTo(arm, place)` | `reachable(arm, place)` | `path_clear(place)` |
/// | `Pick(arm, object)` | `holding(arm, object)` | `arm_ok`, `hand_empty(arm)`, `reachable(arm, object)` |
/// | `Place(arm, object, region#n)` | `in_region(object, region)` | (`room_for(object, region#n)`,) `arm_ok`, `holding(arm, object)`, `reachable(arm, region#n)` |
/// | `PutDown(arm, object)` | `hand_empty(arm)` | `holding(arm, object)` |
/// | `MoveAside(arm, object, place)` | `path_clear(place)` | `arm_ok`, `holding(arm, object)` |
/// | `MakeRoom(arm, occupant, object, place)` | `room_for(object, place)` | `arm_ok`, `holding(arm, occupant)` |
/// | `PushAside(object, place)` | `path_clear(place)` | `robot_at(push(object))` |
/// | `WaitUntilClear(place)` | `path_clear(place)` (a mover crosses) | — |
/// | `GoTo(place)` | `robot_at(place)` | — |
/// | `Recharge` | `battery_ok` | `robot_at(charger)` |
///
/// Continuous parameters are bound when a template is instantiated, HBF style: base poses
/// from which the arm reaches the place (IK over the URDF chain), routes (OMPL over the FCL
/// scene), placements that are free in the region, push starts beside the blocking object.
// clang-format on
Domain make_manipulation_domain(ManipulationContext& ctx);

}  // namespace pabt::planner::manipulation
