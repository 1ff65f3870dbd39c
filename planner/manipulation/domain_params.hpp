#pragma once

#include <cstddef>
#include <cstdint>

namespace pabt::planner::manipulation {

/// The manipulation domain's tunables. The defaults suit the shipped robots and scenes.
struct DomainParams {
  // Conditions.
  double battery_low = 20.0;            ///< `battery_ok` holds at or above this level
  double at_pose_distance = 0.12;       ///< `robot_at(pose)`: metres from the pose
  double at_pose_heading = 0.35;        ///< ... and radians of heading error
  double path_check_resolution = 0.05;  ///< metres between swept poses of `path_clear`
  /// Objects on one route that `blocks` and MoveAside consider, in the order the drive meets
  /// them: one way to clear the route per blocker, and a doorway holds a few at most.
  std::size_t max_blockers_per_route = 8;

  // Base motion.
  double base_speed = 0.5;             ///< m/s
  double base_turn_rate = 1.5;         ///< rad/s
  double base_goal_min_radius = 0.30;  ///< base poses sampled this far from a target at least
  double base_goal_max_radius = 0.80;  ///< ... and at most
  double route_reuse_distance = 0.25;  ///< a route is resumed when the base is this close to it
  /// Metres around the box of a route's start and goal that its search may use before it
  /// searches the whole floor: room for a detour around what stands between them.
  double route_window_margin = 2.0;
  /// A route found at the planner's resolution is swept again every this many metres (the
  /// base controller moves 2 mm per step at the defaults); when it grazes something between two
  /// of the planner's checks, it is planned again keeping `route_clearance` metres from
  /// everything away from its ends (planner/motion/base_clearance.hpp).
  double route_sweep_resolution = 0.005;
  double route_clearance = 0.03;
  /// Metres from its start or goal within which a route may touch the place's own bodies
  /// (it starts next to what it just reached for, or drives onto a place): the base's half
  /// diagonal (0.35 m for the robots in scenarios/robots) and a margin.
  double route_end_contact_radius = 0.4;
  /// A release's route passes over its release point when it comes nearer to it than its goal
  /// does, by more than these metres: the goal's own approach (its last segment ending there)
  /// never makes them up, so the drive goes past the point, not up to it.
  double release_route_past_goal = 0.05;
  /// States an OMPL query may check in its search for a path: what a query that finds none
  /// costs (a sampling planner cannot prove there is none, so it searches until its budget
  /// runs out). A bound of work, so that such a query, and the run after it, repeats on any
  /// machine. In the scenario library (seeds 1–20, 3 208 searches that succeeded) a search
  /// that succeeds checks about 320 states (median) and 4 600 at the 99th percentile; three
  /// checked 46 000–50 000, with a dual-arm robot. The ones that find none are
  /// blocking_cube's, about two a run.
  std::size_t motion_search_checks = 50'000;
  /// Seconds an OMPL query may search: a backstop for a machine too slow to check
  /// `motion_search_checks` states in it (they take about 0.35 s here).
  double motion_time_budget = 2.0;
  int base_pose_tries = 150;
  /// Radians a working arm turns on its first joint per try to travel clear of a broken one:
  /// the smallest turn that clears keeps the robot as narrow as it can be for its routes.
  double travel_turn_step = 0.1;

  // Arm motion.
  double arm_joint_speed = 1.2;     ///< rad/s
  double pregrasp_distance = 0.08;  ///< metres back along the approach
  double lift_height = 0.10;        ///< metres above a grasp or placement, after it
  /// A release approach whose direction rises more steeply than this (its cosine with the
  /// world's up) is not tried: the arm cannot put an object down from below.
  double highest_release_approach = 0.1;
  int placement_tries = 300;
  /// Grasp candidates tried per approach family (top-down, side), not over all: a tall object
  /// lists its eight side grasps first, and a bound over all of them never got to the top-down
  /// ones.
  int grasp_tries_per_family = 6;
  /// Metres around the base searched for a floor spot to put an object down: a little more
  /// than the shipped arms reach, so that IK, not the box, decides what the arm reaches.
  double put_down_reach = 0.85;
  /// Base poses tried on rings around the robot, and the rings' radii in metres, for a drive
  /// to a free put-down spot: few tries per ring, since each costs a placement search. The far
  /// ring (max_step to far_step) is tried only when the near one offers no spot.
  int put_down_detour_tries = 12;
  double put_down_detour_min_step = 0.5;
  double put_down_detour_max_step = 1.5;
  double put_down_detour_far_step = 4.0;
  double put_down_clearance = 0.45;  ///< metres kept between a put-down object and any route
  /// Metres between the placement a MakeRoom empties and where it puts the occupant: the base
  /// stands 0.3–0.8 m from a placement to reach it, and the occupant must not take that room.
  double make_room_clearance = 0.6;
  /// Placements ignoring the objects that a MakeRoom binding compares by their occupants.
  std::size_t make_room_candidates = 8;

  // Pushing.
  double push_distance = 0.55;  ///< metres the base drives through a pushed object
  double push_standoff = 0.10;  ///< metres between the base's front and the object at the start

  // Waiting for a mover to pass.
  double wait_timeout = 30.0;  ///< seconds
  /// Seconds an arm motion stopped by a mover waits for it to move on before it is tried
  /// again: about a control cycle of the movers, not so often that each retry re-plans.
  double mover_retry_period = 0.5;

  std::uint64_t seed = 1;  ///< seeds every sampler and motion query of the domain
};

}  // namespace pabt::planner::manipulation
