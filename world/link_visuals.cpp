#include "world/link_visuals.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <tuple>

#include "world/link_mesh_reader.hpp"
#include "world/package_resolver.hpp"
#include "world/urdf_parse.hpp"
#include "world/world_error.hpp"

namespace pabt::world {
namespace {

bool positive(double v) {
  return std::isfinite(v) && v > 0.0;
}

// A material gives a colour unless it is urdfdom's default black with a texture (the colour
// was not written; pabt draws no textures).
std::optional<Color> colour_of(const urdf::Visual& v) {
  if (!v.material) return std::nullopt;
  const urdf::Color& c = v.material->color;
  const bool unset = c.r == 0.0f && c.g == 0.0f && c.b == 0.0f && c.a == 1.0f;
  if (unset && !v.material->texture_filename.empty()) return std::nullopt;
  return Color{c.r, c.g, c.b, c.a};
}

// The meshes read so far, by file and scale: a published robot names one file for several
// links (both wheels), and the page embeds each once.
using MeshKey = std::tuple<std::string, double, double, double>;

class VisualReader {
 public:
  VisualReader(std::filesystem::path urdf, std::string text, PackageResolver resolver)
      : urdf_(std::move(urdf)), text_(std::move(text)), resolver_(std::move(resolver)) {}

  // The visual, or a WorldError "URDF:LINE:COL: link 'L': ...".
  LinkVisual read(const std::string& link, std::size_t index, const urdf::Visual& v) {
    LinkVisual out;
    out.origin = to_isometry(v.origin);
    out.color = colour_of(v);
    if (!out.origin.matrix().allFinite()) fail(link, index, "the visual origin is not finite");
    if (!v.geometry) fail(link, index, "the visual has no geometry");
    switch (v.geometry->type) {
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(*v.geometry);
        if (!positive(b.dim.x) || !positive(b.dim.y) || !positive(b.dim.z))
          fail(link, index, "a visual box needs a positive size");
        out.shape = Shape::box(b.dim.x, b.dim.y, b.dim.z);
        break;
      }
      case urdf::Geometry::SPHERE: {
        const double r = static_cast<const urdf::Sphere&>(*v.geometry).radius;
        if (!positive(r)) fail(link, index, "a visual sphere needs a positive radius");
        out.shape = Shape::sphere(r);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(*v.geometry);
        if (!positive(c.radius) || !positive(c.length))
          fail(link, index, "a visual cylinder needs a positive radius and length");
        out.shape = Shape::cylinder(c.radius, c.length);
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& m = static_cast<const urdf::Mesh&>(*v.geometry);
        out.mesh = mesh(link, index, m);
        Eigen::Vector3d lo = out.mesh->vertices.front(), hi = lo;
        for (const Eigen::Vector3d& p : out.mesh->vertices) {
          lo = lo.cwiseMin(p);
          hi = hi.cwiseMax(p);
        }
        const Eigen::Vector3d size = hi - lo;
        out.shape = Shape::box(size.x(), size.y(), size.z());
        break;
      }
    }
    return out;
  }

 private:
  [[noreturn]] void fail(const std::string& link, std::size_t index, const std::string& why) const {
    throw WorldError(urdf_.string() + ":" +
                     LinkMeshReader::mesh_position(text_, link, index, "visual") + ": link '" +
                     link + "': " + why);
  }

  std::shared_ptr<const TriangleMesh> mesh(const std::string& link, std::size_t index,
                                           const urdf::Mesh& m) {
    const Eigen::Vector3d scale(m.scale.x, m.scale.y, m.scale.z);
    std::filesystem::path file;
    try {
      if (!scale.allFinite() || scale.cwiseAbs().minCoeff() == 0.0)
        throw WorldError("the mesh scale must be finite and non-zero");
      file = resolver_.resolve(m.filename, urdf_.parent_path());
      const MeshKey key{file.lexically_normal().string(), scale.x(), scale.y(), scale.z()};
      auto [at, added] = meshes_.try_emplace(key);
      if (added) {
        try {
          at->second = std::make_shared<const TriangleMesh>(load_triangle_mesh(file, scale));
        } catch (...) {
          meshes_.erase(at);
          throw;
        }
      }
      return at->second;
    } catch (const WorldError& e) {
      std::string why = e.what();
      if (!file.empty()) why += " (resolved to " + file.string() + ")";
      fail(link, index, "visual mesh '" + m.filename + "': " + why);
    }
  }

  std::filesystem::path urdf_;
  std::string text_;
  PackageResolver resolver_;
  std::map<MeshKey, std::shared_ptr<const TriangleMesh>> meshes_;
};

}  // namespace

RobotVisuals load_robot_visuals(const std::filesystem::path& urdf, const PackageMap& packages) {
  std::ifstream in(urdf);
  if (!in) throw WorldError(urdf.string() + ": cannot read the file");
  std::stringstream text;
  text << in.rdbuf();
  std::string errors;
  const urdf::ModelInterfaceSharedPtr model = parse_urdf(text.str(), errors);
  if (!model) throw WorldError(urdf.string() + ": does not parse as URDF: " + errors);
  RobotVisuals out;
  out.robot = model->getName();
  VisualReader reader(urdf, text.str(),
                      PackageResolver(packages, PackageResolver::search_path_from_environment()));
  for (const auto& [name, link] : model->links_) {
    if (link->visual_array.empty()) continue;
    std::vector<LinkVisual> visuals;
    try {
      for (std::size_t k = 0; k < link->visual_array.size(); ++k)
        visuals.push_back(reader.read(name, k, *link->visual_array[k]));
    } catch (const WorldError& e) {
      out.problems.emplace_back(e.what());
      continue;
    }
    out.links.emplace(name, std::move(visuals));
  }
  return out;
}

}  // namespace pabt::world
