#pragma once

#include "world/pose.hpp"
#include "world/robot_model.hpp"
#include "world/scene_spec.hpp"

namespace pabt::planner::manipulation {

/// The radius (metres) of the smallest vertical cylinder about the base's centre that holds
/// the robot's collision geometry with its arms at `q`: what a drive sweeps on either side of
/// its route, whatever the heading. Boxes and cylinders count by their corners, meshes by
/// their vertices.
double footprint_radius(const world::RobotModel& robot, const world::ArmJoints& q);

/// The radius (metres) of the smallest vertical cylinder about an object's centre that holds
/// `shape` in any orientation (half its diagonal): how far the object reaches towards a
/// route, however it comes to rest.
double object_reach(const world::Shape& shape);

/// How far (metres, planar) an object's centre must stay from the centre line of a bound
/// route so that `path_clear` never finds it on that route: the robot's footprint and the
/// object's reach, plus `resume_distance` (`DomainParams::route_reuse_distance`), since the
/// rest of a route is swept from wherever the base is within that distance of it. A spot
/// nearer than this can block the route from one pose the robot resumes it from and not from
/// another: an object carried aside there is found "in the way" again and carried about.
double route_clearance(double footprint, const world::Shape& shape, double resume_distance);

}  // namespace pabt::planner::manipulation
