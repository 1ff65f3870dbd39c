#pragma once

// The pieces the scene families build from: rooms, walls with doorways, tables and shelves,
// objects on the floor or on furniture, regions, free spots, and the claims (scene.hpp) a
// task of carrying an object into a region makes.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "executive/generate/scene.hpp"
#include "executive/generate/scene_random.hpp"

namespace pabt::generate {

/// Base tuck leaves the base's corners 0.36 m from its centre; a doorway must be wider than
/// twice that for the base to pass, and the families draw widths just above it.
inline constexpr double kDoorMin = 0.80;

/// The colours objects are drawn in.
inline const std::vector<std::string> kObjectColors{"green", "red", "blue", "yellow", "orange"};

/// The spot a `free_floor_spot` found; throws std::runtime_error when it found none, and the
/// generator draws the scene again (scene_generator.cpp).
std::pair<double, double> spot_or_throw(const std::optional<std::pair<double, double>>& spot);

/// "in_region(object, region)".
std::string in_region(const std::string& object, const std::string& region);

/// A room of `width` x `depth` centred on the origin, the robot at its west side facing east,
/// dual-armed with probability `dual_arm_chance`.
void room(Scene& s, SceneRandom& rng, double width, double depth, double dual_arm_chance);

/// A wall along y at `x`, across the floor, with doorways (centre y, width) in it.
void wall_with_doors(Scene& s, const std::string& name, double x,
                     std::vector<std::pair<double, double>> doors, double thickness = 0.1);

/// A table standing on the floor: centre (x, y), size, height.
BoxBody& add_table(Scene& s, const std::string& name, double x, double y, double size_x,
                   double size_y, double height);

/// A small object of a drawn shape (mostly 5 cm cubes; cylinders, spheres, other boxes).
ObjectBody random_object(SceneRandom& rng, const std::string& name, const std::string& color);

/// Puts the object on the floor, or on top of the furniture, at (x, y).
ObjectBody& place_on_floor(Scene& s, ObjectBody o, double x, double y);
ObjectBody& place_on(Scene& s, ObjectBody o, const BoxBody& support, double x, double y);

/// A region over the floor or over a furniture top: centre (x, y), half sides.
RegionBox& floor_region(Scene& s, const std::string& name, double x, double y, double hx,
                        double hy);
RegionBox& top_region(Scene& s, const std::string& name, const BoxBody& support, double x, double y,
                      double hx, double hy);

/// True when (x, y) is at least `gap` from every piece of furniture, object, region, mover
/// waypoint and the robot's start.
bool clear_spot(const Scene& s, double x, double y, double gap);

/// A floor spot in the box that is `clear_spot` by `gap`; none after 200 draws.
std::optional<std::pair<double, double>> free_floor_spot(const Scene& s, SceneRandom& rng,
                                                         double min_x, double min_y, double max_x,
                                                         double max_y, double gap);

/// The claims of carrying `object` into `region` (released at its centre): the grasp where
/// the object is, the release over the region. `moved`: objects gone by then, besides the one
/// carried.
void claim_carry(Scene& s, const std::string& object, const std::string& region,
                 std::vector<std::string> moved = {}, std::vector<std::string> arms = {});

/// The release point a claim of `claim_carry` uses: the region's centre at the height the
/// object rests at on the region's support.
Vec3 release_point(const Scene& s, const ObjectBody& o, const RegionBox& r);

const RegionBox& region(const Scene& s, const std::string& name);

/// Simulated seconds a run needs for `carries` carries of `metres` of driving each, with room
/// for planning, re-tries and waits.
double time_for(int carries, double metres);

}  // namespace pabt::generate
