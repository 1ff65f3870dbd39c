#include "world/robot_model_builder.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <sstream>

#include "world/pose.hpp"
#include "world/urdf_parse.hpp"
#include "world/world_error.hpp"

namespace pabt::world {
namespace {

bool finite(double v) {
  return std::isfinite(v);
}

bool finite(const urdf::Pose& p) {
  return finite(p.position.x) && finite(p.position.y) && finite(p.position.z) &&
         finite(p.rotation.x) && finite(p.rotation.y) && finite(p.rotation.z) &&
         finite(p.rotation.w);
}

std::string number_text(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

const char* type_name(JointType t) {
  switch (t) {
    case JointType::Fixed:
      return "fixed";
    case JointType::Revolute:
      return "revolute";
    case JointType::Continuous:
      return "continuous";
    case JointType::Prismatic:
      return "prismatic";
  }
  return "?";
}

}  // namespace

RobotModel RobotModelBuilder::build() {
  out_.name_ = urdf_.getName();
  out_.source_ = file_;
  add_links_depth_first();
  resolve_mimics();
  if (options_.arm_groups.empty())
    find_arms_by_name();
  else
    add_declared_arms();
  finish_arms();
  hold_joints();
  mark_moving_joints();
  compute_base_offsets();
  compute_workspaces();
  return std::move(out_);
}

// ---- reporting ------------------------------------------------------------------------------

void RobotModelBuilder::fail(const std::string& what) const {
  throw WorldError(file_.string() + ": " + what);
}

std::string RobotModelBuilder::place_of(std::string_view kind, const std::string& name,
                                        std::string_view attribute) const {
  const std::size_t line =
      attribute.empty() ? text_.line_of(kind, name) : text_.line_of(kind, name, attribute);
  return file_.string() + (line == 0 ? "" : ":" + std::to_string(line));
}

void RobotModelBuilder::fail_at(std::string_view kind, const std::string& name,
                                const std::string& what, std::string_view attribute) const {
  throw WorldError(place_of(kind, name, attribute) + ": " + what);
}

void RobotModelBuilder::fail_option(const std::string& subject, const std::string& place,
                                    const std::string& what) const {
  throw RobotOptionError(subject, place + ": " + what);
}

// ---- links ----------------------------------------------------------------------------------

// Depth first, parents before children, children in file order; with an explicit stack, as
// a chain is as deep as the file is long.
void RobotModelBuilder::add_links_depth_first() {
  if (urdf_.links_.size() > kMaxRobotLinks)
    fail("the robot has " + std::to_string(urdf_.links_.size()) + " links; at most " +
         std::to_string(kMaxRobotLinks) + " are supported");
  for (const auto& [name, joint] : urdf_.joints_)
    if (joint->parent_link_name == joint->child_link_name)
      fail_at("joint", name,
              "joint '" + name + "': its child is its parent ('" + joint->child_link_name + "')");
  const urdf::LinkConstSharedPtr root = urdf_.getRoot();
  if (!root) fail("the model has no root link");
  std::set<const urdf::Link*> seen;
  std::vector<std::pair<const urdf::Link*, int>> stack{{root.get(), -1}};
  while (!stack.empty()) {
    const auto [l, parent] = stack.back();
    stack.pop_back();
    if (!seen.insert(l).second)
      fail_at("link", l->name, "link '" + l->name + "' is reached twice: the joints form a loop");
    const int index = add_link(*l, parent);
    for (auto c = l->child_links.rbegin(); c != l->child_links.rend(); ++c)
      stack.emplace_back(c->get(), index);
  }
}

void RobotModelBuilder::check_inertial(const urdf::Link& l) const {
  const urdf::Inertial& in = *l.inertial;
  if (!finite(in.mass) || in.mass < 0.0)
    fail_at("link", l.name,
            "link '" + l.name + "': mass " + number_text(in.mass) +
                " must be a finite number, not negative",
            "value");
  for (const auto& [label, v] :
       {std::pair{"ixx", in.ixx}, std::pair{"iyy", in.iyy}, std::pair{"izz", in.izz}})
    if (!finite(v) || v < 0.0)
      fail_at("link", l.name,
              "link '" + l.name + "': inertia " + label + " " + number_text(v) +
                  " must be a finite number, not negative",
              label);
  for (const auto& [label, v] :
       {std::pair{"ixy", in.ixy}, std::pair{"ixz", in.ixz}, std::pair{"iyz", in.iyz}})
    if (!finite(v))
      fail_at("link", l.name,
              "link '" + l.name + "': inertia " + label + " must be a finite number", label);
  if (!finite(in.origin))
    fail_at("link", l.name, "link '" + l.name + "': the inertial origin must be finite");
}

int RobotModelBuilder::add_link(const urdf::Link& l, int parent) {
  if (l.inertial) check_inertial(l);
  LinkModel link;
  link.name = l.name;
  link.parent = parent;
  std::string mimics;
  if (const auto& j = l.parent_joint) {
    read_joint(*j, link);
    if (j->mimic) mimics = j->mimic->joint_name;
  }
  for (std::size_t c = 0; c < l.collision_array.size(); ++c) {
    if (!finite(l.collision_array[c]->origin))
      fail_at("link", l.name, "link '" + l.name + "': a collision origin must be finite", "xyz");
    link.collisions.push_back(collision_of(l.name, c, *l.collision_array[c]));
  }
  const int index = static_cast<int>(out_.links_.size());
  out_.links_.push_back(std::move(link));
  mimic_leader_.push_back(std::move(mimics));
  return index;
}

void RobotModelBuilder::read_joint(const urdf::Joint& j, LinkModel& link) {
  link.joint = j.name;
  if (!finite(j.parent_to_joint_origin_transform))
    fail_at("joint", j.name, "joint '" + j.name + "': the origin must be finite", "xyz");
  link.joint_origin = to_isometry(j.parent_to_joint_origin_transform);
  switch (j.type) {
    case urdf::Joint::FIXED:
      link.joint_type = JointType::Fixed;
      return;
    case urdf::Joint::REVOLUTE:
      link.joint_type = JointType::Revolute;
      break;
    case urdf::Joint::CONTINUOUS:
      link.joint_type = JointType::Continuous;
      break;
    case urdf::Joint::PRISMATIC:
      link.joint_type = JointType::Prismatic;
      break;
    case urdf::Joint::FLOATING:
    case urdf::Joint::PLANAR:
      fail_at("joint", j.name,
              "joint '" + j.name + "' is " +
                  (j.type == urdf::Joint::FLOATING ? "floating" : "planar") +
                  ": not supported (the root link is the mobile base, which pabt moves itself; "
                  "every other joint is fixed, revolute, continuous or prismatic)");
    default:
      fail_at("joint", j.name, "joint '" + j.name + "': unknown joint type");
  }
  const Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
  if (!axis.allFinite())
    fail_at("joint", j.name, "joint '" + j.name + "': the axis must be finite", "xyz");
  if (axis.norm() < 1e-9) fail_at("joint", j.name, "joint '" + j.name + "': the axis is zero");
  link.axis = axis.normalized();
  if (j.mimic && !(finite(j.mimic->multiplier) && finite(j.mimic->offset)))
    fail_at("joint", j.name,
            "joint '" + j.name + "': the mimic multiplier and offset must be finite", "multiplier");
  if (j.limits &&
      !(finite(j.limits->lower) && finite(j.limits->upper) && finite(j.limits->velocity)))
    fail_at("joint", j.name, "joint '" + j.name + "': the limits must be finite numbers", "lower");
  if (j.limits) link.max_velocity = j.limits->velocity > 0.0 ? j.limits->velocity : 1.0;
  if (link.joint_type == JointType::Continuous) {
    link.lower = -std::numbers::pi;
    link.upper = std::numbers::pi;
    return;
  }
  if (!j.limits)
    fail_at("joint", j.name,
            "joint '" + j.name + "': a " + type_name(link.joint_type) + " joint needs <limit>");
  link.lower = j.limits->lower;
  link.upper = j.limits->upper;
  if (link.lower > link.upper)
    fail_at("joint", j.name, "joint '" + j.name + "': lower limit above upper limit", "lower");
}

// Collision sizes are metres, finite and positive: FCL and Bullet take a zero, negative or
// NaN size without complaint and then answer every query wrong.
void RobotModelBuilder::check_size(const std::string& link, std::string_view attribute,
                                   double v) const {
  if (!finite(v) || v <= 0.0)
    fail_at("link", link,
            "link '" + link + "': collision " + std::string(attribute) + " " + number_text(v) +
                " must be a positive number (metres)",
            attribute);
}

LinkCollision RobotModelBuilder::collision_of(const std::string& link, std::size_t index,
                                              const urdf::Collision& c) const {
  const Eigen::Isometry3d origin = to_isometry(c.origin);
  if (c.geometry->type != urdf::Geometry::MESH) return {shape_of(link, *c.geometry), origin, {}};
  const auto& m = static_cast<const urdf::Mesh&>(*c.geometry);
  return meshes_.read(link, index, m.filename, Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z),
                      origin);
}

Shape RobotModelBuilder::shape_of(const std::string& link, const urdf::Geometry& g) const {
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(g);
      for (const double v : {b.dim.x, b.dim.y, b.dim.z})
        check_size(link, "size", v);
      return Shape::box(b.dim.x, b.dim.y, b.dim.z);
    }
    case urdf::Geometry::SPHERE: {
      const double radius = static_cast<const urdf::Sphere&>(g).radius;
      check_size(link, "radius", radius);
      return Shape::sphere(radius);
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(g);
      check_size(link, "radius", c.radius);
      check_size(link, "length", c.length);
      return Shape::cylinder(c.radius, c.length);
    }
    case urdf::Geometry::MESH:
      break;  // collision_of
  }
  fail("link '" + link + "': unknown geometry type");
}

// ---- joints ---------------------------------------------------------------------------------

// Each mimic joint is tied to the joint at the end of its chain of leaders, the multipliers
// and offsets composed, so forward kinematics looks one leader up, never a chain.
void RobotModelBuilder::resolve_mimics() {
  for (std::size_t i = 0; i < out_.links_.size(); ++i) {
    if (mimic_leader_[i].empty()) continue;
    LinkModel& link = out_.links_[i];
    const urdf::JointConstSharedPtr own = urdf_.getJoint(link.joint);
    double multiplier = own->mimic->multiplier;
    double offset = own->mimic->offset;
    std::size_t leader = i;
    std::string name = mimic_leader_[i];
    for (std::size_t hops = 0;; ++hops) {
      const auto found = out_.find_joint(name);
      if (!found)
        fail_at(
            "joint", link.joint,
            "joint '" + link.joint + "' mimics joint '" + name + "', which the robot does not have",
            "joint");
      if (hops > out_.links_.size() || *found == i)
        fail_at("joint", link.joint, "joint '" + link.joint + "': its mimic leaders form a loop",
                "joint");
      leader = *found;
      const LinkModel& l = out_.links_[leader];
      if (l.joint_type == JointType::Fixed)
        fail_at("joint", link.joint,
                "joint '" + link.joint + "' mimics joint '" + name + "', which is fixed", "joint");
      if (mimic_leader_[leader].empty()) break;
      const urdf::JointConstSharedPtr next = urdf_.getJoint(l.joint);
      offset += multiplier * next->mimic->offset;
      multiplier *= next->mimic->multiplier;
      name = mimic_leader_[leader];
    }
    link.mimic_of = static_cast<int>(leader);
    link.mimic_multiplier = multiplier;
    link.mimic_offset = offset;
  }
}

// The joints no arm moves and no gripper opens keep one position all run: the scenario's, or
// zero clamped to the limits.
void RobotModelBuilder::hold_joints() {
  const auto held = [](const LinkModel& l) {
    return l.joint_type != JointType::Fixed && l.mimic_of < 0 && l.joint_index < 0 &&
           l.finger_index < 0;
  };
  for (LinkModel& l : out_.links_)
    if (held(l)) l.held_position = std::clamp(0.0, l.lower, l.upper);
  for (const auto& [name, value] : options_.held_joints) {
    const std::string subject = "robot.joints." + name;
    const auto found = out_.find_joint(name);
    if (!found) fail_option(subject, file_.string(), "the robot has no joint '" + name + "'");
    LinkModel& l = out_.links_[*found];
    const std::string place = place_of("joint", name);
    const std::string joint = "joint '" + name + "'";
    if (l.joint_type == JointType::Fixed)
      fail_option(subject, place, joint + " is fixed: it has no position to hold");
    if (l.mimic_of >= 0)
      fail_option(subject, place,
                  joint + " mimics joint '" + out_.links_[l.mimic_of].joint +
                      "': give the position of that one");
    if (l.joint_index >= 0)
      fail_option(subject, place,
                  joint + " is a joint of arm '" + out_.arms_[l.arm].name +
                      "' (its start is robot.arm_start)");
    if (l.finger_index >= 0)
      fail_option(subject, place,
                  joint + " is a gripper joint of arm '" + out_.arms_[l.arm].name +
                      "' (it opens and closes with the hand)");
    if (!std::isfinite(value)) fail_option(subject, place, joint + ": the position must be finite");
    if (l.joint_type == JointType::Continuous) {
      l.held_position = wrap_angle(value);
      continue;
    }
    if (value < l.lower || value > l.upper)
      fail_option(subject, place_of("joint", name, "lower"),
                  joint + ": position " + number_text(value) + " is outside its limits [" +
                      number_text(l.lower) + ", " + number_text(l.upper) + "]");
    l.held_position = value;
  }
}

// A mimic of an arm or finger joint moves with it, so it must be moved by that arm; a mimic
// of a held joint is held with it.
void RobotModelBuilder::mark_moving_joints() {
  for (LinkModel& l : out_.links_) {
    const auto own_moves = [](const LinkModel& m) {
      return m.joint_index >= 0 || m.finger_index >= 0;
    };
    if (l.mimic_of < 0) {
      l.moves = own_moves(l);
      continue;
    }
    const LinkModel& leader = out_.links_[l.mimic_of];
    l.moves = own_moves(leader);
    if (l.moves && l.arm != leader.arm)
      fail_at("joint", l.joint,
              "joint '" + l.joint + "' mimics joint '" + leader.joint + "' of arm '" +
                  out_.arms_[leader.arm].name +
                  "' but that arm does not move it: a mimic joint of an arm must be below the "
                  "arm's first joint",
              "joint");
  }
}

void RobotModelBuilder::compute_base_offsets() {
  out_.base_offsets_.assign(out_.links_.size(), Eigen::Isometry3d::Identity());
  for (std::size_t i = 1; i < out_.links_.size(); ++i) {
    const LinkModel& l = out_.links_[i];
    if (l.arm >= 0) continue;
    out_.base_offsets_[i] =
        l.joint_type == JointType::Fixed
            ? out_.base_offsets_[l.parent] * l.joint_origin
            : out_.base_offsets_[l.parent] * joint_transform(l, out_.joint_position(l, {}, 1.0));
  }
}

// The sum of the link offsets from link `top` down the arm to its TCP, plus the travel of the
// prismatic joints on the way: no joint positions put the TCP farther than that from `top`'s
// frame.
double RobotModelBuilder::chain_length(const ArmModel& arm, int top) const {
  double length = 0.0;
  for (int l = arm.tcp_link; l != top; l = out_.links_[l].parent) {
    const LinkModel& link = out_.links_[l];
    length += link.joint_origin.translation().norm();
    if (link.joint_type == JointType::Prismatic)
      length += std::max(std::abs(link.lower), std::abs(link.upper));
  }
  return length;
}

bool RobotModelBuilder::is_below(int l, int ancestor) const {
  for (int p = out_.links_[l].parent; p >= 0; p = out_.links_[p].parent)
    if (p == ancestor) return true;
  return false;
}

// The ball around the first joint with radius `reach`, moved to the second joint when the
// first turns about an axis through it (a turret: yaw, then a pitch joint straight above):
// that joint then stays put whatever the first does, and the ball shrinks by the offset. A
// first joint that slides (a torso lift) keeps the ball at it, its travel in the radius.
void RobotModelBuilder::compute_workspaces() {
  for (ArmModel& arm : out_.arms_) {
    const int first = arm.joints.front().link;
    const LinkModel& first_link = out_.links_[first];
    Eigen::Isometry3d centre = out_.base_offsets_[first_link.parent] * first_link.joint_origin;
    int centre_link = first_link.parent;
    if (rotates(first_link.joint_type)) {
      centre_link = first;
      if (arm.joints.size() > 1) {
        const int second = arm.joints[1].link;
        Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();  // first → second joint
        for (int l = second; l != first; l = out_.links_[l].parent)
          offset = out_.links_[l].joint_origin * offset;
        const Eigen::Vector3d along = offset.translation();
        if (along.cross(first_link.axis).norm() <= 1e-9 * std::max(1.0, along.norm())) {
          centre = centre * offset;
          centre_link = second;
        }
      }
    }
    arm.workspace_centre = centre.translation();
    arm.workspace_radius =
        chain_length(arm, centre_link) -
        (centre_link == first_link.parent ? first_link.joint_origin.translation().norm() : 0.0);
  }
}

}  // namespace pabt::world
