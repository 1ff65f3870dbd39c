#include "world/scene_geometry_check.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "world/collision_scene.hpp"
#include "world/default_tuck.hpp"
#include "world/geometry.hpp"
#include "world/text.hpp"

namespace pabt::world {
namespace {

std::string metres(double v) {
  std::ostringstream out;
  out.precision(3);
  out << v << " m";
  return out.str();
}

bool held_at_start(const SceneSpec& spec, const std::string& object) {
  return spec.robot.initially_held && spec.robot.initially_held->second == object;
}

// Untilted furniture whose footprint holds `xy`: the z of its top; nothing otherwise.
std::optional<double> top_under(const FurnitureSpec& f, const Eigen::Vector3d& xy) {
  if (std::abs(f.pitch) > 1e-9 || std::abs(f.roll) > 1e-9) return std::nullopt;
  const Eigen::Vector3d local =
      furniture_pose(f).inverse() * Eigen::Vector3d(xy.x(), xy.y(), f.position.z());
  if (std::abs(local.x()) > f.size.x() / 2 || std::abs(local.y()) > f.size.y() / 2)
    return std::nullopt;
  return f.position.z() + f.size.z() / 2;
}

// The object's shape made smaller by `margin` on every side, for "overlaps by more than".
Shape shrunk(const Shape& s, double margin) {
  switch (s.type) {
    case ShapeType::Box:
      return Shape::box(std::max(1e-4, s.size.x() - 2 * margin),
                        std::max(1e-4, s.size.y() - 2 * margin),
                        std::max(1e-4, s.size.z() - 2 * margin));
    case ShapeType::Sphere:
      return Shape::sphere(std::max(1e-4, s.radius - margin));
    case ShapeType::Cylinder:
      return Shape::cylinder(std::max(1e-4, s.radius - margin),
                             std::max(1e-4, s.length - 2 * margin));
  }
  return s;
}

class GeometryCheck {
 public:
  GeometryCheck(const SceneSpec& spec, const RobotModel& robot)
      : spec_(spec), robot_(robot), scene_(robot, spec.robot.self_collision) {
    for (const FurnitureSpec& f : spec.furniture)
      scene_.add_body(f.name, BodyCategory::Furniture,
                      {{Shape::box(f.size.x(), f.size.y(), f.size.z())}}, furniture_pose(f));
  }

  std::optional<SceneProblem> run() {
    if (auto p = robot_start()) return p;
    for (const ObjectSpec& o : spec_.objects)
      if (!held_at_start(spec_, o.name))
        if (auto p = object(o)) return p;
    for (const RegionSpec& r : spec_.regions)
      if (auto p = region(r)) return p;
    return std::nullopt;
  }

 private:
  std::optional<SceneProblem> robot_start() const {
    // As the simulation starts it (an arm the scenario leaves out starts tucked).
    const ArmJoints q = start_joints(robot_, spec_.robot.arm_start, [this](const ArmJoints& j) {
      return scene_.self_collision(j).has_value();
    });
    // Furniture only: an arm may rest on the floor, and self-contact is the URDF's business.
    const auto hit =
        scene_.robot_config_collision(spec_.robot.start, q, IgnoreSet().add(BodyCategory::Robot));
    if (!hit) return std::nullopt;
    const Pose2& s = spec_.robot.start;
    std::ostringstream where;
    where << "(x " << s.x << ", y " << s.y << ", theta " << s.theta << ")";
    return SceneProblem{"robot.start", "the robot at its start " + where.str() +
                                           " touches furniture " + quote(*hit)};
  }

  std::optional<SceneProblem> object(const ObjectSpec& o) {
    const std::string owner = "object " + quote(o.name);
    const double bottom = o.position.z() - o.shape.height() / 2;
    if (bottom < -kSupportTolerance) {
      return SceneProblem{o.name, owner + " reaches below the floor (its bottom at z = " +
                                      metres(bottom) + "; the floor is z = 0)"};
    }
    const std::string probe = "\x01probe";
    scene_.add_body(probe, BodyCategory::Object, {{shrunk(o.shape, kSupportTolerance)}},
                    make_pose(o.position, o.yaw));
    std::optional<std::string> inside;
    for (const FurnitureSpec& f : spec_.furniture)
      if (!inside && scene_.collide(probe, f.name)) inside = f.name;
    scene_.remove_body(probe);
    if (inside) return SceneProblem{o.name, owner + " is inside furniture " + quote(*inside)};
    if (bottom <= kSupportTolerance) return std::nullopt;  // on the floor
    for (const FurnitureSpec& f : spec_.furniture) {
      if (std::abs(f.pitch) > 1e-9 || std::abs(f.roll) > 1e-9) return std::nullopt;  // a ramp
      if (const auto top = top_under(f, o.position);
          top && *top <= bottom + kSupportTolerance && *top >= bottom - kSupportTolerance)
        return std::nullopt;
    }
    for (const ObjectSpec& other : spec_.objects) {
      if (other.name == o.name) continue;
      const double top = other.position.z() + other.shape.height() / 2;
      const Eigen::Vector2d d = (other.position - o.position).head<2>();
      if (std::abs(top - bottom) <= kSupportTolerance &&
          d.norm() <= std::max(other.shape.size.x(), other.shape.size.y()))
        return std::nullopt;  // stacked
    }
    return SceneProblem{o.name, owner + " floats: its bottom is at z = " + metres(bottom) +
                                    " with neither the floor nor a furniture or object top "
                                    "under it (objects start resting)"};
  }

  std::optional<SceneProblem> region(const RegionSpec& r) const {
    double top = 0.0;
    for (const ArmModel& a : robot_.arms())
      top = std::max(top, a.workspace_centre.z() + a.workspace_radius);
    double tallest = 0.0;
    for (const ObjectSpec& o : spec_.objects)
      tallest = std::max(tallest, o.shape.height());
    for (const EventSpec& e : spec_.events)
      if (e.kind == EventSpec::Kind::AddObject)
        tallest = std::max(tallest, e.new_object.shape.height());
    if (r.min.z() <= top + tallest) return std::nullopt;
    return SceneProblem{r.name, "region " + quote(r.name) + " starts at z = " + metres(r.min.z()) +
                                    ", out of every arm's reach: no TCP of robot " +
                                    quote(robot_.name()) + " gets above z = " + metres(top) +
                                    " from any base pose"};
  }

  const SceneSpec& spec_;
  const RobotModel& robot_;
  CollisionScene scene_;
};

}  // namespace

std::optional<SceneProblem> find_geometry_problem(const SceneSpec& spec, const RobotModel& robot) {
  return GeometryCheck(spec, robot).run();
}

}  // namespace pabt::world
