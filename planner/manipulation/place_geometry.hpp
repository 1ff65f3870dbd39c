#pragma once

// Where the places of the manipulation domain are in the world now, and which bodies they
// stand for: one definition for every owner that plans towards a place (routes, reaches,
// base goals), apart from the registry of names (places.hpp), which needs no world.

#include <optional>
#include <string_view>

#include <Eigen/Geometry>

#include "planner/manipulation/places.hpp"
#include "world/collision_scene.hpp"
#include "world/simulation.hpp"

namespace pabt::planner::manipulation {

/// The world point a place stands for now (an object's centre, a region's centre at its
/// floor, a placement's centre, the charger on the floor); nullopt for an unknown place or a
/// removed object.
std::optional<Eigen::Vector3d> place_point(const world::Simulation& sim,
                                           const PlaceRegistry& places, std::string_view place);
/// The bodies a place stands for (its object, or the region or furniture of a bound
/// place): reaching the place may touch them, so routes to it and sweeps of them ignore them.
world::IgnoreSet place_bodies(const world::Simulation& sim, const PlaceRegistry& places,
                              std::string_view place);

}  // namespace pabt::planner::manipulation
