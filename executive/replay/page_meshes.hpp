#pragma once

// The robot's visual geometry as the replay page carries it (docs/replay.md): each link's
// `<visual>` elements (world/link_visuals.hpp) beside its collision shapes in the scene, and
// each distinct mesh once, compact: positions quantised to 16 bits over the mesh's bounding
// box, indices 16 or 32 bits, both base64 in the page's JSON, the triangles capped.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "world/link_visuals.hpp"
#include "world/mesh_loader.hpp"

namespace pabt::executive::replay {

/// The triangles the page draws of one mesh at most. A published link mesh has a few
/// thousand; a scanned one hundreds of thousands, which would make a page of tens of
/// megabytes and a slow first frame. Past the cap a mesh is decimated by vertex clustering
/// (its vertices merged on a grid made coarser until the triangles fit), and drawn as its
/// bounding box when nothing is left of it.
inline constexpr std::size_t kMaxPageMeshTriangles = 4000;

/// A mesh as the page draws it: vertex `i` is `min + step * q[i]` per axis.
struct CompactMesh {
  std::array<double, 3> min{};
  std::array<double, 3> step{};
  std::vector<std::uint16_t> positions;  ///< x, y, z per vertex
  std::vector<std::uint32_t> indices;    ///< three per triangle
  std::size_t source_triangles = 0;      ///< before decimation
  bool decimated = false;
};

/// `mesh` with at most `max_triangles` triangles (`kMaxPageMeshTriangles`), quantised; no
/// triangles when decimation left none (the page then draws the bounding box).
CompactMesh compact_mesh(const world::TriangleMesh& mesh,
                         std::size_t max_triangles = kMaxPageMeshTriangles);

/// Standard base64 (RFC 4648, with padding) of `bytes` bytes at `data`.
std::string base64(const void* data, std::size_t bytes);

/// What the page's data gets from the visuals: `meshes` (one entry per distinct mesh:
/// "min", "step", "positions" base64 Uint16, "indices" base64 Uint16 or Uint32 by
/// "index_bytes", "vertices", "triangles", "source_triangles"), and for each link of the
/// scene's `robot.links` that `visuals` has, a "visuals" list ({"shape", "origin", "color"}; a
/// mesh's shape is {"type": "mesh", "mesh": index, "size": its bounding box}).
struct PageVisuals {
  nlohmann::ordered_json meshes = nlohmann::ordered_json::array();
  std::size_t links_drawn = 0;  ///< links drawn from their visuals
  std::size_t triangles = 0;    ///< over the meshes embedded
  std::size_t decimated = 0;    ///< meshes decimated to the cap
};

/// Adds the visuals to `robot` (the scene line's `robot` object) and returns the meshes.
PageVisuals add_visuals(nlohmann::ordered_json& robot, const world::RobotVisuals& visuals);

}  // namespace pabt::executive::replay
