#include "world/link_mesh_reader.hpp"

#include <algorithm>

#include "world/mesh_loader.hpp"
#include "world/world_error.hpp"

namespace pabt::world {
namespace {

// The start of the `<link ... name="LINK"` tag, or npos.
std::size_t find_link_tag(std::string_view text, std::string_view link) {
  for (std::size_t at = text.find("<link"); at != std::string_view::npos;
       at = text.find("<link", at + 1)) {
    const std::size_t end = text.find('>', at);
    const std::string_view tag = text.substr(at, end == std::string_view::npos ? end : end - at);
    for (const char quote : {'"', '\''}) {
      const std::string attribute = "name=" + std::string(1, quote) + std::string(link) + quote;
      if (tag.find(attribute) != std::string_view::npos) return at;
    }
  }
  return std::string_view::npos;
}

}  // namespace

LinkMeshReader::LinkMeshReader(std::filesystem::path urdf, std::string text,
                               PackageResolver resolver)
    : urdf_(std::move(urdf)), text_(std::move(text)), resolver_(std::move(resolver)) {}

std::string LinkMeshReader::mesh_position(std::string_view text, std::string_view link,
                                          std::size_t collision, std::string_view element) {
  const std::string tag = "<" + std::string(element);
  std::size_t at = find_link_tag(text, link);
  for (std::size_t k = 0; at != std::string_view::npos && k <= collision; ++k)
    at = text.find(tag, at + 1);
  if (at != std::string_view::npos) at = text.find("<mesh", at);
  if (at == std::string_view::npos) return "1:1";
  const std::size_t line = 1 + std::count(text.begin(), text.begin() + at, '\n');
  const std::size_t line_start = text.rfind('\n', at);
  const std::size_t column = at - (line_start == std::string_view::npos ? 0 : line_start + 1) + 1;
  return std::to_string(line) + ":" + std::to_string(column);
}

LinkCollision LinkMeshReader::read(std::string_view link, std::size_t collision,
                                   const std::string& filename, const Eigen::Vector3d& scale,
                                   const Eigen::Isometry3d& origin) const {
  std::filesystem::path file;
  try {
    file = resolver_.resolve(filename, urdf_.parent_path());
    const std::shared_ptr<const CollisionMesh> mesh = load_collision_mesh(file, scale);
    const Eigen::Vector3d size = mesh->max - mesh->min;
    return {Shape::box(size.x(), size.y(), size.z()), origin, mesh};
  } catch (const WorldError& e) {
    std::string why = e.what();
    if (!file.empty()) why += " (resolved to " + file.string() + ")";
    throw WorldError(urdf_.string() + ":" + mesh_position(text_, link, collision) + ": link '" +
                     std::string(link) + "': mesh '" + filename + "': " + why);
  }
}

}  // namespace pabt::world
