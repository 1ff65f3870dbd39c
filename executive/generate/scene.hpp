#pragma once

// A generated scene before it is written: the world, the task, what the run is expected to
// show, and the claims its feasibility witness must prove (docs/generated-scenes.md). The
// families (scene_families.hpp) fill it; the witness (scene_witness.hpp) checks the claims
// and writes why the scene is feasible; `scene_yaml` writes it as a scenario file
// (docs/scenario-format.md).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace pabt::generate {

struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;
};

/// Furniture: an axis-aligned box standing on the floor (tables, shelves, walls).
struct BoxBody {
  std::string name;
  Vec3 size;    ///< full extents
  Vec3 centre;  ///< centre; z = size.z / 2 for a box on the floor
  std::string color = "brown";
  double top() const { return centre.z + size.z / 2; }
};

struct ObjectBody {
  std::string name;
  std::string shape = "box";  ///< box, cylinder or sphere
  Vec3 size{0.05, 0.05, 0.05};
  double radius = 0.025;  ///< cylinders and spheres
  double length = 0.1;    ///< cylinders
  Vec3 position;
  std::string color = "green";
  std::vector<std::string> tags;

  double half_height() const;
  /// Half the side of the square the object covers on its support (a disc for round shapes).
  double half_width() const;
};

/// The region's box; an object is in it when its centre is.
struct RegionBox {
  std::string name;
  Vec3 min, max;
};

struct MoverBody {
  std::string name;
  double radius = 0.2;  ///< a cylinder 0.12 m tall
  std::vector<Vec3> waypoints;
  double speed = 0.3;
  std::string mode = "once";
  double start_time = 0.0;
};

/// "Some arm of the robot reaches `target` top-down from a base pose that a route from the
/// start leads to": what a grasp of an object or a release over a region needs.
struct ReachClaim {
  std::string what;               ///< for the witness: "grasp cube_1", "place cube_1 in bin"
  Vec3 target;                    ///< the TCP: an object's centre, a placement's centre
  bool release = false;           ///< a placement: the object's footprint there must be free
  double half_width = 0.025;      ///< of the object released, for the free-placement test
  std::vector<std::string> arms;  ///< the arms that may reach; empty: any
  /// Objects not where the file puts them when this reach is needed (carried, moved aside,
  /// taken): left out of the route's obstacles.
  std::vector<std::string> moved;
  /// Obstacles standing on the floor then that the file does not show there: a mover parked,
  /// an object placed earlier. Discs: centre and radius.
  std::vector<std::pair<Vec3, double>> extra_obstacles;
};

/// "No route from the start reaches any base pose from which `target` is in reach while
/// these discs stand on the floor": what makes a scene unachievable, or an order of goals
/// forced.
struct CutClaim {
  std::string what;  ///< "the cart parked in the doorway cuts every route to cube"
  Vec3 target;
  std::vector<std::pair<Vec3, double>> discs;
  /// Objects of the file that stand in the way too: the route is open without them and the
  /// discs, cut with them.
  std::vector<std::string> blockers;
  std::vector<std::string> moved;  ///< as in ReachClaim
};

struct Scene {
  std::string family;
  std::uint64_t seed = 1;
  std::string name;
  std::string description;

  bool dual_arm = false;
  std::string robot_dir;  ///< folder of single_arm.urdf and dual_arm.urdf, as the file names it
  double start_x = 0.0, start_y = 0.0, start_theta = 0.0;
  std::optional<std::pair<std::string, std::string>> holding;  ///< arm, object

  double floor_min_x = -3.0, floor_min_y = -2.5, floor_max_x = 3.0, floor_max_y = 2.5;

  std::vector<BoxBody> furniture;
  std::vector<ObjectBody> objects;
  std::vector<RegionBox> regions;
  std::vector<MoverBody> movers;
  /// YAML flow mappings, one per event or fault ("{name: ..., at: 3, remove_object: cube}").
  std::vector<std::string> events;
  std::vector<std::string> faults;
  std::vector<std::string> goals;  ///< literals, or `{for_each: TAG, goal: "..."}` mappings

  double max_sim_time = 120.0;

  std::string expect_outcome = "goal_reached";
  std::string unachievable_condition;     ///< with outcome unachievable
  std::vector<std::string> expect_facts;  ///< flow mappings ("{event_fired: cube_taken}")

  std::vector<ReachClaim> reaches;
  std::vector<CutClaim> cuts;
  /// The family's own reasons (an order of goals, a time bound), written into the witness.
  std::vector<std::string> reasons;
  /// Filled by the witness: one line per claim proved.
  std::vector<std::string> witness;

  std::vector<std::string> arm_names() const;
  std::string urdf() const;  ///< robot_dir joined with the robot's file name
  const ObjectBody* object(const std::string& name) const;
};

/// The scenario file: a comment block (how it was generated, why it is feasible), then the
/// keys of docs/scenario-format.md.
std::string scene_yaml(const Scene& scene);

/// `text` as a YAML double-quoted scalar: a path with ':', '#', spaces or quotes in it stays
/// one string.
std::string yaml_quoted(const std::string& text);

/// A number for a file meant for people: at most `digits` decimals, no "-0".
std::string number(double v, int digits = 3);

}  // namespace pabt::generate
