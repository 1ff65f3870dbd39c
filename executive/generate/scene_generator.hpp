#pragma once

// `pabt generate scene`: one scene of a family (scene_families.hpp) per seed, redrawn until
// its feasibility witness (scene_witness.hpp) holds, written as a scenario file.

#include <cstdint>
#include <filesystem>
#include <string>

namespace pabt::generate {

struct SceneOptions {
  std::string family;
  std::uint64_t seed = 1;
  /// The folder of the robots (single_arm.urdf, dual_arm.urdf) as the file should name it:
  /// absolute, or relative to where the file will be saved.
  std::string robot_dir = "robots";
  /// The same folder as this process can read it (for the witness's kinematics).
  std::filesystem::path robot_dir_on_disk = "robots";
};

/// The scenario as YAML text. Deterministic per (family, seed). Throws std::invalid_argument
/// for an unknown family, std::runtime_error when no draw of the seed has a witness.
std::string scene_yaml_for(const SceneOptions& options);

}  // namespace pabt::generate
