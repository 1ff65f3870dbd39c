#pragma once

// Making room in a goal region that other objects occupy: a placement is bound where the
// object fits once the occupants are gone, `room_for(object, placement)` guards the Place, and
// MakeRoom carries an occupant off to a spot that blocks nothing (the `path_clear` /
// MoveAside pattern, for a placement instead of a route).

#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "planner/domain.hpp"
#include "planner/manipulation/manipulation_context.hpp"

namespace pabt::planner::manipulation {

/// The first object (by name) that `object`'s shape, at the pose bound to `placement`, would
/// overlap: an object resting there, not one a gripper holds, nor `object` itself. Nullopt
/// when there is room (or `placement` is not a bound placement, or `object` is gone).
std::optional<std::string> placement_occupant(ManipulationContext& ctx, const std::string& object,
                                              const std::string& placement);

/// True when no other object rests where `object` would go at `placement`: the
/// `room_for(object, placement)` predicate. Asked every tick: one FCL query against the
/// objects alone.
bool room_for(ManipulationContext& ctx, const std::string& object, const std::string& placement);

/// A placement of `object` in `region` that is free of furniture but overlaps objects: where it
/// fits once they have been moved. Among the candidates found, the one with the fewest
/// occupants (each must be carried off). Nullopt, with `why_not`, when the object does not fit
/// in the region even when it is empty: that goal stays unachievable.
std::optional<Eigen::Isometry3d> sample_placement_making_room(ManipulationContext& ctx,
                                                              const std::string& object,
                                                              const world::RegionSpec& region,
                                                              std::string* why_not = nullptr);

/// Whether a put-down of `object` at `centre` (on the floor, world frame) keeps clear of every
/// placement bound to be emptied (`Place::room_made`): `DomainParams::make_room_clearance`
/// from its centre, so that nothing carried off or put down lands back in the way, and the base
/// can still stand there to reach it. Every PutDown, MoveAside and MakeRoom asks it.
bool clear_of_emptied_placements(const ManipulationContext& ctx, const Eigen::Vector2d& centre);

/// Where a MakeRoom may put `occupant` down: clear of the emptied placements, and with its
/// footprint outside every region, where other objects may be bound to go.
bool keeps_room_clear(const ManipulationContext& ctx, const std::string& occupant,
                      const Eigen::Vector2d& centre);

/// `MakeRoom(arm, occupant, object, placement)`: achieves `room_for(object, placement)` by
/// carrying the occupant (held: `holding(arm, occupant)`) to a free floor spot within reach
/// that keeps clear of the routes, of the placement and of every region (`keeps_room_clear`).
/// `room_for` comes true as soon as the occupant is lifted; a MakeRoom preempted then leaves
/// the occupant in the hand, and the PutDown that empties the hand keeps clear of the
/// placement too.
ActionTemplate make_room_template(ManipulationContext& ctx);

}  // namespace pabt::planner::manipulation
