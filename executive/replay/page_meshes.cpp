#include "executive/replay/page_meshes.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <unordered_map>

#include <Eigen/Geometry>

#include "executive/pose_json.hpp"

namespace pabt::executive::replay {

namespace {

using Json = nlohmann::ordered_json;

using pose_json::pose7;
using pose_json::rounded;

Json shape_json(const world::Shape& s) {
  switch (s.type) {
    case world::ShapeType::Box:
      return Json{{"type", "box"},
                  {"size", Json::array({rounded(s.size.x(), 1e3), rounded(s.size.y(), 1e3),
                                        rounded(s.size.z(), 1e3)})}};
    case world::ShapeType::Sphere:
      return Json{{"type", "sphere"}, {"radius", rounded(s.radius, 1e3)}};
    case world::ShapeType::Cylinder:
      return Json{{"type", "cylinder"},
                  {"radius", rounded(s.radius, 1e3)},
                  {"length", rounded(s.length, 1e3)}};
  }
  return Json{};
}

// The triangles of `mesh` with its vertices merged on a grid of `cells` cells along its longest
// side (each cell's vertices become their mean); triangles that lose a corner, and repeats,
// are dropped.
void cluster(const world::TriangleMesh& mesh, const Eigen::Vector3d& lo, double longest,
             std::size_t cells, std::vector<Eigen::Vector3d>& vertices,
             std::vector<std::array<int, 3>>& triangles) {
  const double cell = longest / static_cast<double>(cells);
  const auto index = [&](double v, double origin) {
    return std::min<std::uint64_t>(static_cast<std::uint64_t>((v - origin) / cell), cells);
  };
  const std::uint64_t side = cells + 1;
  std::unordered_map<std::uint64_t, int> cell_of;
  std::vector<Eigen::Vector3d> sums;
  std::vector<int> counts, remap(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d& v = mesh.vertices[i];
    const std::uint64_t key =
        index(v.x(), lo.x()) + side * (index(v.y(), lo.y()) + side * index(v.z(), lo.z()));
    const auto [at, added] = cell_of.try_emplace(key, static_cast<int>(sums.size()));
    if (added) {
      sums.push_back(Eigen::Vector3d::Zero());
      counts.push_back(0);
    }
    sums[at->second] += v;
    ++counts[at->second];
    remap[i] = at->second;
  }
  vertices.resize(sums.size());
  for (std::size_t c = 0; c < sums.size(); ++c)
    vertices[c] = sums[c] / counts[c];
  triangles.clear();
  std::set<std::array<int, 3>> seen;
  for (const auto& t : mesh.triangles) {
    const std::array<int, 3> r{remap[t[0]], remap[t[1]], remap[t[2]]};
    if (r[0] == r[1] || r[1] == r[2] || r[0] == r[2]) continue;
    std::array<int, 3> sorted = r;
    std::sort(sorted.begin(), sorted.end());
    if (seen.insert(sorted).second) triangles.push_back(r);
  }
}

}  // namespace

CompactMesh compact_mesh(const world::TriangleMesh& mesh, std::size_t max_triangles) {
  CompactMesh out;
  out.source_triangles = mesh.triangles.size();
  if (mesh.vertices.empty()) return out;
  Eigen::Vector3d lo = mesh.vertices.front(), hi = lo;
  for (const Eigen::Vector3d& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  std::vector<Eigen::Vector3d> vertices = mesh.vertices;
  std::vector<std::array<int, 3>> triangles = mesh.triangles;
  if (triangles.size() > max_triangles) {
    out.decimated = true;
    const double longest = (hi - lo).maxCoeff();
    // From a fine grid to a coarse one: the first that fits keeps the most of the shape.
    for (std::size_t cells = 1024; cells >= 1; cells = cells * 3 / 4) {
      cluster(mesh, lo, longest, cells, vertices, triangles);
      if (triangles.size() <= max_triangles || cells == 1) break;
    }
    if (triangles.size() > max_triangles) triangles.clear();
  }
  if (triangles.empty()) return out;
  for (int a = 0; a < 3; ++a) {
    out.min[a] = lo[a];
    out.step[a] = (hi[a] - lo[a]) / 65535.0;
  }
  out.positions.reserve(3 * vertices.size());
  for (const Eigen::Vector3d& v : vertices) {
    for (int a = 0; a < 3; ++a) {
      const double q = out.step[a] > 0.0 ? std::round((v[a] - lo[a]) / out.step[a]) : 0.0;
      out.positions.push_back(static_cast<std::uint16_t>(std::clamp(q, 0.0, 65535.0)));
    }
  }
  out.indices.reserve(3 * triangles.size());
  for (const auto& t : triangles)
    for (int k : t)
      out.indices.push_back(static_cast<std::uint32_t>(k));
  return out;
}

std::string base64(const void* data, std::size_t bytes) {
  static constexpr char kDigits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* p = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((bytes + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes; i += 3) {
    const std::uint32_t n = (std::uint32_t{p[i]} << 16) |
                            (i + 1 < bytes ? std::uint32_t{p[i + 1]} << 8 : 0u) |
                            (i + 2 < bytes ? std::uint32_t{p[i + 2]} : 0u);
    out.push_back(kDigits[(n >> 18) & 63]);
    out.push_back(kDigits[(n >> 12) & 63]);
    out.push_back(i + 1 < bytes ? kDigits[(n >> 6) & 63] : '=');
    out.push_back(i + 2 < bytes ? kDigits[n & 63] : '=');
  }
  return out;
}

namespace {

// Little-endian bytes of `values` as `Bytes`-byte integers (the page reads them into typed
// arrays, which take the platform's order: little-endian on every browser's hardware).
template <std::size_t Bytes, typename T>
std::string little_endian_base64(const std::vector<T>& values) {
  std::vector<unsigned char> bytes;
  bytes.reserve(Bytes * values.size());
  for (const T v : values)
    for (std::size_t b = 0; b < Bytes; ++b)
      bytes.push_back(
          static_cast<unsigned char>((static_cast<std::uint64_t>(v) >> (8 * b)) & 0xFF));
  return base64(bytes.data(), bytes.size());
}

Json mesh_json(const CompactMesh& m) {
  const std::size_t vertices = m.positions.size() / 3;
  const bool wide = vertices > 65535;
  return Json{
      {"min", Json::array({m.min[0], m.min[1], m.min[2]})},
      {"step", Json::array({m.step[0], m.step[1], m.step[2]})},
      {"vertices", vertices},
      {"triangles", m.indices.size() / 3},
      {"source_triangles", m.source_triangles},
      {"index_bytes", wide ? 4 : 2},
      {"positions", little_endian_base64<2>(m.positions)},
      {"indices", wide ? little_endian_base64<4>(m.indices) : little_endian_base64<2>(m.indices)}};
}

}  // namespace

PageVisuals add_visuals(Json& robot, const world::RobotVisuals& visuals) {
  PageVisuals out;
  std::map<const world::TriangleMesh*, std::size_t> embedded;  // mesh -> index in out.meshes
  for (Json& link : robot.at("links")) {
    const auto found = visuals.links.find(link.at("name").get<std::string>());
    if (found == visuals.links.end()) continue;
    Json list = Json::array();
    for (const world::LinkVisual& v : found->second) {
      Json shape = shape_json(v.shape);
      if (v.mesh) {
        auto at = embedded.find(v.mesh.get());
        if (at == embedded.end()) {
          const CompactMesh m = compact_mesh(*v.mesh);
          // Nothing left to draw: the bounding box stands in (`shape` already is it).
          if (!m.indices.empty()) {
            out.triangles += m.indices.size() / 3;
            if (m.decimated) ++out.decimated;
            out.meshes.push_back(mesh_json(m));
            at = embedded.emplace(v.mesh.get(), out.meshes.size() - 1).first;
          }
        }
        if (at != embedded.end()) {
          shape = Json{{"type", "mesh"}, {"mesh", at->second}, {"size", shape["size"]}};
        }
      }
      // A box stands centred on its origin; a mesh's vertices are in the origin's frame.
      Eigen::Isometry3d origin = v.origin;
      if (v.mesh && shape["type"] == "box") {
        Eigen::Vector3d lo = v.mesh->vertices.front(), hi = lo;
        for (const Eigen::Vector3d& p : v.mesh->vertices) {
          lo = lo.cwiseMin(p);
          hi = hi.cwiseMax(p);
        }
        origin = origin * Eigen::Translation3d(0.5 * (lo + hi));
      }
      Json entry{{"shape", std::move(shape)}, {"origin", pose7(origin)}};
      if (v.color) {
        entry["color"] = Json::array({rounded(v.color->r, 1e3), rounded(v.color->g, 1e3),
                                      rounded(v.color->b, 1e3), rounded(v.color->a, 1e3)});
      }
      list.push_back(std::move(entry));
    }
    link["visuals"] = std::move(list);
    ++out.links_drawn;
  }
  return out;
}

}  // namespace pabt::executive::replay
