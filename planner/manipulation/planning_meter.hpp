#pragma once

// The planning-work meter of the manipulation domain: the counts of its motion queries
// (`MotionStats`), and whether a query made now is planning. Its own owner, apart from the
// geometry that does the work (robot_checker.hpp, route_book.hpp, reach_planner.hpp), so that
// each of those counts through one narrow interface and the run report reads one object.

#include "planner/manipulation/motion_stats.hpp"

namespace pabt::planner::manipulation {

/// Counts the domain's geometric work. Single threaded, like the executive.
class PlanningMeter {
 public:
  /// While one lives, the domain's collision checks and IK solves count as planning work
  /// (`MotionStats::planning_work`). Scopes nest: a refinement's scope and the motion queries
  /// inside it count each query once. What is queried outside every scope (conditions ticked,
  /// actions checking as they run) is not planning, as it is not in the planning CPU time
  /// either.
  class Scope {
   public:
    explicit Scope(PlanningMeter& meter) : meter_(meter) { ++meter_.planning_depth_; }
    ~Scope() { --meter_.planning_depth_; }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    PlanningMeter& meter_;
  };

  MotionStats& stats() { return stats_; }
  const MotionStats& stats() const { return stats_; }

  /// Counts one configuration checked against the world as planning work, inside a `Scope`
  /// only: conditions ticked and actions checking as they run are not planning.
  void count_collision_check() {
    if (planning_depth_ > 0) ++stats_.planning_work.collision_checks;
  }
  /// Counts one IK solve: always in `MotionStats::ik_queries`, inside a `Scope` as planning.
  void count_ik_solve() {
    ++stats_.ik_queries;
    if (planning_depth_ > 0) ++stats_.planning_work.ik_solves;
  }

 private:
  MotionStats stats_;
  int planning_depth_ = 0;  ///< open `Scope`s
};

}  // namespace pabt::planner::manipulation
