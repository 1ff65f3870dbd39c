#include "executive/generate/scene_generator.hpp"

#include <stdexcept>

#include "executive/generate/scene.hpp"
#include "executive/generate/scene_families.hpp"
#include "executive/generate/scene_witness.hpp"

namespace pabt::generate {

namespace {

// Draws that fail their witness (a layout with no room, a reach the arm lacks) are redrawn
// from the next sub-seed; a family whose draws fail this often has a bug.
constexpr int kMaxDraws = 100;

std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

std::uint64_t name_hash(const std::string& s) {
  std::uint64_t h = 0xCBF29CE484222325ULL;  // FNV-1a
  for (const unsigned char c : s)
    h = (h ^ c) * 0x100000001B3ULL;
  return h;
}

std::string padded(std::uint64_t seed) {
  std::string s = std::to_string(seed);
  return s.size() < 3 ? std::string(3 - s.size(), '0') + s : s;
}

}  // namespace

std::string scene_yaml_for(const SceneOptions& o) {
  const SceneFamily* family = find_scene_family(o.family);
  if (family == nullptr) {
    std::string known;
    for (const auto& f : scene_families())
      known += (known.empty() ? "" : ", ") + std::string(f.name);
    throw std::invalid_argument("unknown scene family '" + o.family + "'; known: " + known);
  }
  std::string last;
  for (int draw = 0; draw < kMaxDraws; ++draw) {
    SceneRandom rng(
        splitmix(splitmix(o.seed ^ name_hash(o.family)) + static_cast<std::uint64_t>(draw)));
    Scene s;
    s.family = o.family;
    s.seed = o.seed;
    s.name = o.family + "_s" + padded(o.seed);
    s.robot_dir = o.robot_dir;
    try {
      family->build(s, rng);
    } catch (const std::runtime_error& e) {
      last = e.what();
      continue;
    }
    const std::filesystem::path urdf =
        o.robot_dir_on_disk / (s.dual_arm ? "dual_arm.urdf" : "single_arm.urdf");
    last = check_witness(s, urdf);
    if (!last.empty()) continue;
    if (draw > 0) {
      s.reasons.insert(s.reasons.begin(), "draw " + std::to_string(draw + 1) +
                                              " of this seed (the earlier draws had no witness)");
    }
    return scene_yaml(s);
  }
  throw std::runtime_error("no draw of " + o.family + " seed " + std::to_string(o.seed) +
                           " has a feasibility witness (last: " + last + ")");
}

}  // namespace pabt::generate
