#pragma once

// The families of generated scenes (`pabt generate scene --family F`): each draws one layout
// and task from a seed and states the claims that make it feasible (or, for parked_mover,
// unachievable). docs/generated-scenes.md describes every family.

#include <span>
#include <string_view>

#include "executive/generate/scene.hpp"
#include "executive/generate/scene_random.hpp"

namespace pabt::generate {

struct SceneFamily {
  std::string_view name;
  std::string_view summary;
  void (*build)(Scene&, SceneRandom&);
};

/// Every family, in a fixed order (the benchmark's).
std::span<const SceneFamily> scene_families();
/// nullptr for an unknown name.
const SceneFamily* find_scene_family(std::string_view name);

// The builders (scene_families_layout.cpp, scene_families_dynamic.cpp).
void build_open_room(Scene&, SceneRandom&);
void build_doorways(Scene&, SceneRandom&);
void build_furniture(Scene&, SceneRandom&);
void build_clutter(Scene&, SceneRandom&);
void build_conflicts(Scene&, SceneRandom&);
void build_occupied_goal(Scene&, SceneRandom&);
void build_movers(Scene&, SceneRandom&);
void build_parked_mover(Scene&, SceneRandom&);
void build_faults(Scene&, SceneRandom&);
void build_events(Scene&, SceneRandom&);

}  // namespace pabt::generate
