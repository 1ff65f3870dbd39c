#pragma once

#include <cstddef>
#include <filesystem>
#include <istream>
#include <optional>
#include <string>
#include <vector>

#include "bt/dot_export.hpp"
#include "world/link_visuals.hpp"

namespace pabt::executive::replay {

/// three.js and its orbit controls, as Debian's `libjs-three` installs them.
struct ThreeJs {
  std::string three;
  std::string orbit_controls;
};

/// Where `load_three` looks: `$PABT_THREE_DIR` when set, else /usr/share/javascript/three.
std::filesystem::path three_dir();
/// Reads three.min.js and examples/js/controls/OrbitControls.js from `dir`. Throws
/// std::runtime_error saying which file is missing and which package installs it.
ThreeJs load_three(const std::filesystem::path& dir = three_dir());

/// What went into a page.
struct PageStats {
  std::size_t bytes = 0;
  std::size_t pose_samples = 0;
  std::size_t ticks = 0;
  std::size_t tree_versions = 0;
  std::size_t tree_versions_drawn = 0;  ///< with an SVG (all, unless they exceed the budget)
  std::size_t timeline_entries = 0;
  std::size_t visual_links = 0;    ///< robot links drawn from their URDF `<visual>`
  std::size_t meshes = 0;          ///< distinct visual meshes embedded
  std::size_t mesh_triangles = 0;  ///< over those meshes, after the cap
  /// What the page could not use, one line each (a visual that could not be read, visuals of
  /// another robot than the trace's): the page draws collision shapes there instead.
  std::vector<std::string> notes;
};

/// How a page is drawn.
struct PageOptions {
  /// The trees' folding of wide nodes (bt::DotOptions::max_children; 0: never fold). A node
  /// that runs or fails at any tick a drawing serves is never folded.
  std::size_t max_tree_children = bt::kDefaultMaxDotChildren;
  /// Finished subtrees drawn as one box (bt::DotOptions::fold_finished): those whose root
  /// succeeds at every tick a drawing serves and none of whose nodes runs or fails at one.
  bool fold_finished = true;
  /// The robot's visual geometry (`load_page_visuals`): each link the trace poses that has
  /// `<visual>` elements is drawn from them, the others from their collision shapes. Unset:
  /// collision shapes only (a trace does not hold visuals).
  std::optional<world::RobotVisuals> visuals = {};
};

/// The visuals of the robot of a scenario (its URDF and `robot.packages`), for
/// `PageOptions::visuals`; unset, with the reason in `note`, when the URDF cannot be read.
std::optional<world::RobotVisuals> load_page_visuals(const world::RobotSpec& robot,
                                                     std::string& note);

/// The replay page of a trace (docs/trace-format.md) as one self-contained HTML document: the
/// page template, stylesheet and script compiled in from executive/replay/, three.js inlined,
/// the run's data as JSON, and each version of the tree rendered to SVG by Graphviz (`dot`,
/// run once for all of them). `trace_name` names the trace in error messages. Throws
/// std::runtime_error ("TRACE:LINE: message") for a line that is not JSON or a trace without
/// the scene and poses a page needs, and when Graphviz fails.
std::string replay_page(std::istream& trace, const std::string& trace_name, const ThreeJs& three,
                        PageStats* stats = nullptr, const PageOptions& options = {});

/// Reads `trace` and writes its page to `page` (creating its folder).
PageStats write_replay_page(const std::filesystem::path& trace, const std::filesystem::path& page,
                            const ThreeJs& three, const PageOptions& options = {});

}  // namespace pabt::executive::replay
