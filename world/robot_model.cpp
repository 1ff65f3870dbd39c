#include "world/robot_model.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "world/link_mesh_reader.hpp"
#include "world/mesh_loader.hpp"
#include "world/pose.hpp"
#include "world/robot_model_builder.hpp"
#include "world/urdf_parse.hpp"
#include "world/urdf_text.hpp"
#include "world/world_error.hpp"

namespace pabt::world {

Eigen::Isometry3d LinkCollision::shape_pose() const {
  if (!mesh) return origin;
  return origin * Eigen::Translation3d(0.5 * (mesh->min + mesh->max));
}

namespace {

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

}  // namespace

RobotModel RobotModel::load(const std::filesystem::path& urdf, const RobotOptions& options) {
  std::ifstream in(urdf);
  if (!in) throw WorldError(urdf.string() + ": cannot read the file");
  std::stringstream read;
  read << in.rdbuf();
  const UrdfText text(std::move(read).str());
  if (const std::size_t line = text.line_deeper_than(kMaxUrdfDepth))
    throw WorldError(urdf.string() + ":" + std::to_string(line) + ": elements nest deeper than " +
                     std::to_string(kMaxUrdfDepth) + " levels (a URDF needs five)");
  if (const auto bad = text.attribute_with_percent()) {
    std::string shown = bad->value.substr(0, 60);  // one line, of a readable length
    for (char& c : shown)
      if (static_cast<unsigned char>(c) < 0x20) c = '?';
    if (shown.size() < bad->value.size()) shown += "...";
    throw WorldError(urdf.string() + ":" + std::to_string(bad->line) + ": <" + bad->element + "> " +
                     bad->attribute + "=\"" + shown +
                     "\": a '%' is refused in a URDF attribute other than a filename (urdfdom "
                     "passes such values to printf as the format)");
  }
  std::string errors;
  const urdf::ModelInterfaceSharedPtr model = parse_urdf(text.text(), errors);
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
      PackageResolver(options.packages, PackageResolver::search_path_from_environment()));
  return RobotModelBuilder(*model, urdf, text, meshes, options).build();
}

std::optional<std::size_t> RobotModel::find_link(std::string_view name) const {
  for (std::size_t i = 0; i < links_.size(); ++i)
    if (links_[i].name == name) return i;
  return std::nullopt;
}

std::optional<std::size_t> RobotModel::find_joint(std::string_view joint) const {
  for (std::size_t i = 1; i < links_.size(); ++i)
    if (links_[i].joint == joint) return i;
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
  for (std::size_t j = 0; j < a.dof(); ++j) {
    const double v = j < q.size() ? q[j] : 0.0;
    out[j] =
        a.joints[j].wraps() ? wrap_angle(v) : std::clamp(v, a.joints[j].lower, a.joints[j].upper);
  }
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
