#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Geometry>

#include "world/pose.hpp"

namespace pabt::planner::manipulation {

/// What a place argument of a predicate names. Objects, regions and the charger come from
/// the scene; placements and base poses are continuous parameters the samplers bound while
/// expanding (HBF: only values that satisfy the preconditions that led here), registered
/// under generated names such as `goal_zone#1` or `push(sphere)`.
enum class PlaceKind {
  Object,     ///< a dynamic object: its current pose
  Region,     ///< a named region: its centre
  Charger,    ///< the charging station
  Placement,  ///< a sampled resting pose of an object's centre inside a region
  BasePose,   ///< a sampled pose for the mobile base (the start of a push)
};

struct Place {
  PlaceKind kind = PlaceKind::Object;
  std::string name;
  std::string entity;  ///< Object: the object; Region/Placement: the region; BasePose: the object
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< Placement: the object's centre
  world::Pose2 base;                                       ///< BasePose
  /// Placement: bound where other objects rested, to be emptied by MakeRoom first. Put-downs
  /// keep clear of it, so that nothing carried off is put back in the way.
  bool room_made = false;
};

/// The named places the domain's literals refer to. Scene places are looked up by their own
/// names; bound places get fresh names that stay valid for the run, and their poses may be
/// re-drawn (a stale placement is re-sampled under the same name, so the tree need not change).
class PlaceRegistry {
 public:
  /// Registers a bound place and returns its name: `stem#n` (n = 1, 2, … per stem), or `stem`
  /// itself when `unique_stem` (one push pose per object).
  std::string bind(Place place, const std::string& stem, bool unique_stem = false);
  Place* find(std::string_view name);
  const Place* find(std::string_view name) const;
  /// Every bound place, by name.
  const std::map<std::string, Place, std::less<>>& bound() const { return bound_; }

 private:
  std::map<std::string, Place, std::less<>> bound_;
  std::map<std::string, int, std::less<>> counters_;
};

}  // namespace pabt::planner::manipulation
