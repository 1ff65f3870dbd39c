#include "world/mesh_loader.hpp"

#include <algorithm>
#include <cmath>
#include <system_error>
#include <utility>
#include <vector>

#include <LinearMath/btConvexHullComputer.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <Eigen/Geometry>
#include <assimp/Importer.hpp>

#include "world/world_error.hpp"

namespace pabt::world {
namespace {

// Volume below which a hull counts as flat: a 1 mm cube.
constexpr double kMinHullVolume = 1e-9;

// `transform`: the node's frame in the mesh's frame.
void add_node(const aiScene& scene, const aiNode& node, const aiMatrix4x4& transform,
              const Eigen::Vector3d& scale, TriangleMesh& out) {
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    const int first = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      out.vertices.emplace_back(scale.x() * p.x, scale.y() * p.y, scale.z() * p.z);
    }
    // Points and lines (which Triangulate leaves alone) carry no volume: skipped.
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;
      out.triangles.push_back({first + static_cast<int>(face.mIndices[0]),
                               first + static_cast<int>(face.mIndices[1]),
                               first + static_cast<int>(face.mIndices[2])});
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    add_node(scene, *node.mChildren[c], transform * node.mChildren[c]->mTransformation, scale, out);
}

}  // namespace

void compute_convex_hull(CollisionMesh& mesh) {
  if (mesh.vertices.empty()) throw WorldError("the mesh is flat (its convex hull has no volume)");
  mesh.hull_vertices.clear();
  mesh.hull_faces.clear();
  mesh.hull_face_count = 0;
  btConvexHullComputer hull;
  hull.compute(mesh.vertices.front().data(), static_cast<int>(sizeof(Eigen::Vector3d)),
               static_cast<int>(mesh.vertices.size()), 0.0, 0.0);
  for (int v = 0; v < hull.vertices.size(); ++v)
    mesh.hull_vertices.emplace_back(hull.vertices[v].x(), hull.vertices[v].y(),
                                    hull.vertices[v].z());
  double volume = 0.0;  // six times, from the fan of each face to the origin
  for (int f = 0; f < hull.faces.size(); ++f) {
    const btConvexHullComputer::Edge* start = &hull.edges[hull.faces[f]];
    const std::size_t count_at = mesh.hull_faces.size();
    mesh.hull_faces.push_back(0);
    const btConvexHullComputer::Edge* e = start;
    do {
      mesh.hull_faces.push_back(e->getSourceVertex());
      ++mesh.hull_faces[count_at];
      e = e->getNextEdgeOfFace();
    } while (e != start);
    const auto corner = [&](int k) -> const Eigen::Vector3d& {
      return mesh.hull_vertices[mesh.hull_faces[count_at + 1 + k]];
    };
    for (int k = 1; k + 1 < mesh.hull_faces[count_at]; ++k)
      volume += corner(0).dot(corner(k).cross(corner(k + 1)));
    ++mesh.hull_face_count;
  }
  mesh.hull_volume = std::abs(volume) / 6.0;
  if (mesh.hull_vertices.size() < 4 || mesh.hull_volume < kMinHullVolume)
    throw WorldError("the mesh is flat (its convex hull has no volume)");
}

namespace {

// Closed and consistently oriented: every directed edge appears once and its reverse once.
bool is_closed(const CollisionMesh& mesh) {
  std::vector<std::pair<int, int>> edges;
  edges.reserve(3 * mesh.triangles.size());
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k)
      edges.emplace_back(t[k], t[(k + 1) % 3]);
  std::sort(edges.begin(), edges.end());
  if (std::adjacent_find(edges.begin(), edges.end()) != edges.end()) return false;
  for (const auto& [a, b] : edges)
    if (!std::binary_search(edges.begin(), edges.end(), std::make_pair(b, a))) return false;
  return true;
}

// The volume a closed surface encloses: the signed volumes of the tetrahedra from the origin
// to each triangle add up to it (its sign tells the orientation, inward or outward).
double enclosed_volume(const CollisionMesh& mesh) {
  double six_volume = 0.0;
  for (const auto& t : mesh.triangles)
    six_volume += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  return std::abs(six_volume) / 6.0;
}

}  // namespace

bool hull_is_faithful(const CollisionMesh& mesh) {
  return !mesh.closed || mesh.hull_volume <= (1.0 + kMaxHullExcess) * mesh.volume;
}

TriangleMesh load_triangle_mesh(const std::filesystem::path& file, const Eigen::Vector3d& scale) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw WorldError("mesh file not found");
  if (!std::filesystem::is_regular_file(file, ec)) throw WorldError("the mesh is not a file");
  if (std::filesystem::file_size(file, ec) == 0) throw WorldError("the mesh file is empty");
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(file.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                           aiProcess_SortByPType);
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    throw WorldError(std::string("cannot read the mesh: ") + importer.GetErrorString());
  TriangleMesh mesh;
  // The root node's transform is Assimp's turn from a file's up axis to Y-up; a URDF's mesh
  // is in the link's frame as written (Z-up), as ROS's geometric_shapes and RViz read it.
  add_node(*scene, *scene->mRootNode, aiMatrix4x4(), scale, mesh);
  if (mesh.triangles.empty()) throw WorldError("the mesh has no triangles");
  return mesh;
}

std::shared_ptr<const CollisionMesh> load_collision_mesh(const std::filesystem::path& file,
                                                         const Eigen::Vector3d& scale) {
  TriangleMesh read = load_triangle_mesh(file, scale);
  auto mesh = std::make_shared<CollisionMesh>();
  mesh->source = file;
  mesh->vertices = std::move(read.vertices);
  mesh->triangles = std::move(read.triangles);
  mesh->min = mesh->max = mesh->vertices.front();
  for (const Eigen::Vector3d& v : mesh->vertices) {
    mesh->min = mesh->min.cwiseMin(v);
    mesh->max = mesh->max.cwiseMax(v);
  }
  compute_convex_hull(*mesh);
  mesh->closed = is_closed(*mesh);
  if (mesh->closed) mesh->volume = enclosed_volume(*mesh);
  mesh->collides_as_hull = hull_is_faithful(*mesh);
  return mesh;
}

}  // namespace pabt::world
