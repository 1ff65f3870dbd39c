#include "world/robot_model.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include "world/link_mesh_reader.hpp"
#include "world/urdf_text.hpp"
#include "world/world_error.hpp"

namespace pabt::world {
namespace {

constexpr std::string_view kGripperSuffix = "_gripper";
constexpr int kMinArmJoints = 3;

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

// urdfdom's errors name the element at fault in brackets ("... for Link [hand]"): the first
// bracketed name that is a link or joint of the file gives the line.
std::size_t line_in_errors(const UrdfText& text, const std::string& errors) {
  for (std::size_t open = errors.find('['); open != std::string::npos;
       open = errors.find('[', open + 1)) {
    const std::size_t close = errors.find(']', open);
    if (close == std::string::npos) break;
    const std::string name = errors.substr(open + 1, close - open - 1);
    for (const char* kind : {"link", "joint"})
      if (const std::size_t line = text.line_of(kind, name)) return line;
  }
  return 0;
}

// urdfdom reports why a file does not parse only through console_bridge; collect the errors
// so that the exception can say it (instead of a bare "parse failed" and a line on stderr).
class ErrorCollector final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR) return;
    if (!errors.empty()) errors += "; ";
    errors += text;
  }
  std::string errors;
};

urdf::ModelInterfaceSharedPtr parse(const std::string& xml, std::string& errors) {
  // console_bridge's handler is process-wide.
  static std::mutex mutex;
  const std::lock_guard lock(mutex);
  ErrorCollector collector;
  console_bridge::useOutputHandler(&collector);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    collector.errors += e.what();
  }
  console_bridge::restorePreviousOutputHandler();
  errors = std::move(collector.errors);
  return model;
}

Eigen::Isometry3d to_isometry(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() =
      Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
  return t;
}

bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() > suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

}  // namespace

std::string gripper_link_name(std::string_view arm) {
  return std::string(arm) + std::string(kGripperSuffix);
}
std::string tcp_link_name(std::string_view arm) {
  return std::string(arm) + "_tcp";
}

/// Turns a parsed urdfdom model into a `RobotModel`, checking the conventions as it goes.
class RobotModelBuilder {
 public:
  RobotModelBuilder(const urdf::ModelInterface& urdf, std::filesystem::path file,
                    const UrdfText& text, const LinkMeshReader& meshes)
      : urdf_(urdf), file_(std::move(file)), text_(text), meshes_(meshes) {}

  RobotModel build() {
    out_.name_ = urdf_.getName();
    out_.source_ = file_;
    add_links_depth_first();
    find_arms();
    compute_base_offsets();
    compute_workspaces();
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw WorldError(file_.string() + ": " + what);
  }
  // FILE:LINE: what, at the element `kind` named `name` (or at its `attribute`).
  [[noreturn]] void fail_at(std::string_view kind, const std::string& name, const std::string& what,
                            std::string_view attribute = {}) const {
    const std::size_t line =
        attribute.empty() ? text_.line_of(kind, name) : text_.line_of(kind, name, attribute);
    if (line == 0) fail(what);
    throw WorldError(file_.string() + ":" + std::to_string(line) + ": " + what);
  }

  // Depth first, parents before children, children in file order; with an explicit stack, as
  // a chain is as deep as the file is long.
  void add_links_depth_first() {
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

  void check_inertial(const urdf::Link& l) const {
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

  int add_link(const urdf::Link& l, int parent) {
    if (l.inertial) check_inertial(l);
    LinkModel link;
    link.name = l.name;
    link.parent = parent;
    if (const auto& j = l.parent_joint) {
      link.joint = j->name;
      if (!finite(j->parent_to_joint_origin_transform))
        fail_at("joint", j->name, "joint '" + j->name + "': the origin must be finite", "xyz");
      link.joint_origin = to_isometry(j->parent_to_joint_origin_transform);
      switch (j->type) {
        case urdf::Joint::FIXED:
          link.joint_type = JointType::Fixed;
          break;
        case urdf::Joint::REVOLUTE: {
          link.joint_type = JointType::Revolute;
          Eigen::Vector3d axis(j->axis.x, j->axis.y, j->axis.z);
          if (!axis.allFinite())
            fail_at("joint", j->name, "joint '" + j->name + "': the axis must be finite", "xyz");
          if (axis.norm() < 1e-9) fail("joint '" + j->name + "': the axis is zero");
          link.axis = axis.normalized();
          break;
        }
        default:
          fail("joint '" + j->name + "': only revolute and fixed joints are supported");
      }
    }
    for (std::size_t c = 0; c < l.collision_array.size(); ++c) {
      if (!finite(l.collision_array[c]->origin))
        fail_at("link", l.name, "link '" + l.name + "': a collision origin must be finite", "xyz");
      link.collisions.push_back(collision_of(l.name, c, *l.collision_array[c]));
    }
    const int index = static_cast<int>(out_.links_.size());
    out_.links_.push_back(std::move(link));
    return index;
  }

  // Collision sizes are metres, finite and positive: FCL and Bullet take a zero, negative or
  // NaN size without complaint and then answer every query wrong.
  void check_size(const std::string& link, std::string_view attribute, double v) const {
    if (!finite(v) || v <= 0.0)
      fail_at("link", link,
              "link '" + link + "': collision " + std::string(attribute) + " " + number_text(v) +
                  " must be a positive number (metres)",
              attribute);
  }

  LinkCollision collision_of(const std::string& link, std::size_t index,
                             const urdf::Collision& c) const {
    const Eigen::Isometry3d origin = to_isometry(c.origin);
    if (c.geometry->type != urdf::Geometry::MESH) return {shape_of(link, *c.geometry), origin, {}};
    const auto& m = static_cast<const urdf::Mesh&>(*c.geometry);
    return meshes_.read(link, index, m.filename, Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z),
                        origin);
  }

  Shape shape_of(const std::string& link, const urdf::Geometry& g) const {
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

  void find_arms() {
    for (std::size_t i = 0; i < out_.links_.size(); ++i) {
      const std::string& name = out_.links_[i].name;
      if (ends_with(name, kGripperSuffix))
        add_arm(name.substr(0, name.size() - kGripperSuffix.size()), static_cast<int>(i));
    }
    if (out_.arms_.empty())
      fail(
          "no arm found: an arm is the chain of revolute joints from the base to a link named "
          "'<arm>_gripper'");
    std::sort(out_.arms_.begin(), out_.arms_.end(),
              [](const ArmModel& a, const ArmModel& b) { return a.name < b.name; });
    for (std::size_t a = 0; a < out_.arms_.size(); ++a)
      assign_links(a);
    for (const LinkModel& l : out_.links_)
      if (l.joint_type == JointType::Revolute && l.arm < 0)
        fail("joint '" + l.joint +
             "' is revolute but belongs to no arm (an arm ends in a link "
             "named '<arm>_gripper')");
  }

  void add_arm(const std::string& arm_name, int gripper) {
    ArmModel arm;
    arm.name = arm_name;
    arm.gripper_link = gripper;
    if (out_.links_[gripper].collisions.empty())
      fail("link '" + out_.links_[gripper].name +
           "': a gripper needs collision geometry (the grasp holds the object to it)");
    // The revolute joints on the way from the gripper up to the root, then base-first.
    std::vector<int> joint_links;
    for (int l = gripper; l > 0; l = out_.links_[l].parent)
      if (out_.links_[l].joint_type == JointType::Revolute) joint_links.push_back(l);
    std::reverse(joint_links.begin(), joint_links.end());
    if (static_cast<int>(joint_links.size()) < kMinArmJoints)
      fail("arm '" + arm_name + "' (the chain from '" + out_.links_[0].name + "' to '" +
           out_.links_[gripper].name + "') has " + std::to_string(joint_links.size()) +
           " revolute joint(s); an arm needs at least " + std::to_string(kMinArmJoints));
    for (int l : joint_links) {
      const urdf::JointConstSharedPtr j = urdf_.getJoint(out_.links_[l].joint);
      JointModel jm;
      jm.name = j->name;
      jm.link = l;
      jm.axis = out_.links_[l].axis;
      if (!j->limits) fail("joint '" + j->name + "': a revolute joint needs <limit>");
      jm.lower = j->limits->lower;
      jm.upper = j->limits->upper;
      if (!finite(jm.lower) || !finite(jm.upper) || !finite(j->limits->velocity))
        fail_at("joint", j->name, "joint '" + j->name + "': the limits must be finite numbers",
                "lower");
      if (jm.lower > jm.upper) fail("joint '" + j->name + "': lower limit above upper limit");
      jm.max_velocity = j->limits->velocity > 0.0 ? j->limits->velocity : 1.0;
      arm.joints.push_back(std::move(jm));
    }
    const std::string tcp = tcp_link_name(arm_name);
    const auto tcp_index = out_.find_link(tcp);
    if (!tcp_index)
      fail("arm '" + arm_name + "': missing TCP link '" + tcp + "' (a link attached to '" +
           out_.links_[gripper].name + "' by a fixed joint)");
    const LinkModel& tcp_link = out_.links_[*tcp_index];
    if (tcp_link.parent != gripper || tcp_link.joint_type != JointType::Fixed)
      fail("arm '" + arm_name + "': link '" + tcp + "' must be attached to '" +
           out_.links_[gripper].name + "' by a fixed joint");
    arm.tcp_link = static_cast<int>(*tcp_index);
    out_.arms_.push_back(std::move(arm));
  }

  // Marks every link below the arm's first joint as moved by the arm, and records the arm's
  // joint indices on the links that carry them.
  void assign_links(std::size_t a) {
    ArmModel& arm = out_.arms_[a];
    const int first = arm.joints.front().link;
    for (std::size_t j = 0; j < arm.joints.size(); ++j)
      out_.links_[arm.joints[j].link].joint_index = static_cast<int>(j);
    // Links are stored depth-first, so a subtree is a contiguous run after its root.
    for (int l = first; l < static_cast<int>(out_.links_.size()); ++l) {
      if (l != first && !is_below(l, first)) break;
      LinkModel& link = out_.links_[l];
      if (link.arm >= 0 && link.arm != static_cast<int>(a))
        fail("link '" + link.name + "' is moved by two arms ('" + out_.arms_[link.arm].name +
             "' and '" + arm.name + "'); arms must branch from the base");
      if (link.joint_type == JointType::Revolute && link.joint_index < 0)
        fail("joint '" + link.joint + "' branches off arm '" + arm.name +
             "' without leading to its gripper");
      link.arm = static_cast<int>(a);
      const auto parent_pos = std::find(arm.links.begin(), arm.links.end(), link.parent);
      arm.parent_slot.push_back(
          parent_pos == arm.links.end() ? -1 : static_cast<int>(parent_pos - arm.links.begin()));
      if (l == arm.tcp_link) arm.tcp_slot = static_cast<int>(arm.links.size());
      arm.links.push_back(l);
    }
    arm.reach = chain_length(arm, first);
  }

  // The sum of the link offsets from link `top` down the arm to its TCP: no joint positions
  // put the TCP farther than that from `top`'s frame.
  double chain_length(const ArmModel& arm, int top) const {
    double length = 0.0;
    for (int l = arm.tcp_link; l != top; l = out_.links_[l].parent)
      length += out_.links_[l].joint_origin.translation().norm();
    return length;
  }

  bool is_below(int l, int ancestor) const {
    for (int p = out_.links_[l].parent; p >= 0; p = out_.links_[p].parent)
      if (p == ancestor) return true;
    return false;
  }

  void compute_base_offsets() {
    out_.base_offsets_.assign(out_.links_.size(), Eigen::Isometry3d::Identity());
    for (std::size_t i = 1; i < out_.links_.size(); ++i) {
      const LinkModel& l = out_.links_[i];
      if (l.arm < 0) out_.base_offsets_[i] = out_.base_offsets_[l.parent] * l.joint_origin;
    }
  }

  // The ball around the first joint with radius `reach`, moved to the second joint when the
  // first turns about an axis through it (a turret: yaw, then a pitch joint straight above):
  // that joint then stays put whatever the first does, and the ball shrinks by the offset.
  void compute_workspaces() {
    for (ArmModel& arm : out_.arms_) {
      const int first = arm.joints.front().link;
      const LinkModel& first_link = out_.links_[first];
      Eigen::Isometry3d centre = out_.base_offsets_[first_link.parent] * first_link.joint_origin;
      int centre_link = first;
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
      arm.workspace_centre = centre.translation();
      arm.workspace_radius = chain_length(arm, centre_link);
    }
  }

  const urdf::ModelInterface& urdf_;
  std::filesystem::path file_;
  const UrdfText& text_;
  const LinkMeshReader& meshes_;
  RobotModel out_;
};

RobotModel RobotModel::load(const std::filesystem::path& urdf, const PackageMap& packages) {
  std::ifstream in(urdf);
  if (!in) throw WorldError(urdf.string() + ": cannot read the file");
  std::stringstream read;
  read << in.rdbuf();
  const UrdfText text(std::move(read).str());
  if (const std::size_t line = text.line_deeper_than(kMaxUrdfDepth))
    throw WorldError(urdf.string() + ":" + std::to_string(line) + ": elements nest deeper than " +
                     std::to_string(kMaxUrdfDepth) + " levels (a URDF needs five)");
  std::string errors;
  const urdf::ModelInterfaceSharedPtr model = parse(text.text(), errors);
  // urdfdom returns a model even when it logged errors: it drops a collision whose geometry
  // does not parse (a NaN size) and goes on, so the error surfaced later as "a gripper needs
  // collision geometry". Any error it reports refuses the file.
  if (!model || !errors.empty()) {
    const std::size_t line = line_in_errors(text, errors);
    throw WorldError(urdf.string() + (line == 0 ? "" : ":" + std::to_string(line)) +
                     ": does not parse as URDF" + (errors.empty() ? std::string() : ": " + errors));
  }
  const LinkMeshReader meshes(
      urdf, text.text(),
      PackageResolver(packages, PackageResolver::search_path_from_environment()));
  return RobotModelBuilder(*model, urdf, text, meshes).build();
}

std::optional<std::size_t> RobotModel::find_link(std::string_view name) const {
  for (std::size_t i = 0; i < links_.size(); ++i)
    if (links_[i].name == name) return i;
  return std::nullopt;
}

std::size_t RobotModel::link_index(std::string_view name) const {
  if (auto i = find_link(name)) return *i;
  throw WorldError("robot '" + name_ + "': unknown link '" + std::string(name) + "'");
}

std::optional<std::size_t> RobotModel::find_arm(std::string_view name) const {
  for (std::size_t i = 0; i < arms_.size(); ++i)
    if (arms_[i].name == name) return i;
  return std::nullopt;
}

std::size_t RobotModel::arm_index(std::string_view name) const {
  if (auto i = find_arm(name)) return *i;
  std::string known;
  for (const ArmModel& a : arms_)
    known += (known.empty() ? "" : ", ") + a.name;
  throw WorldError("robot '" + name_ + "': unknown arm '" + std::string(name) +
                   "' (arms: " + known + ")");
}

std::vector<double> RobotModel::clamp(std::size_t arm, std::span<const double> q) const {
  const ArmModel& a = arms_.at(arm);
  std::vector<double> out(a.dof(), 0.0);
  for (std::size_t j = 0; j < a.dof(); ++j)
    out[j] = std::clamp(j < q.size() ? q[j] : 0.0, a.joints[j].lower, a.joints[j].upper);
  return out;
}

bool RobotModel::within_limits(std::size_t arm, std::span<const double> q) const {
  const ArmModel& a = arms_.at(arm);
  if (q.size() != a.dof()) return false;
  for (std::size_t j = 0; j < a.dof(); ++j)
    if (!(q[j] >= a.joints[j].lower && q[j] <= a.joints[j].upper)) return false;
  return true;
}

ArmJoints RobotModel::zero_joints() const {
  ArmJoints q;
  for (std::size_t a = 0; a < arms_.size(); ++a)
    q.push_back(clamp(a, {}));
  return q;
}

}  // namespace pabt::world
