#include "executive/generate/scene_families.hpp"

#include <array>

namespace pabt::generate {

namespace {

constexpr std::array<SceneFamily, 10> kFamilies{{
    {"open_room", "1-3 objects on the floor of an open room into 1-2 floor regions",
     build_open_room},
    {"doorways",
     "one or two walls with doorways 0.80-1.00 m wide between the objects and the "
     "regions",
     build_doorways},
    {"furniture",
     "tables (0.4-0.8 m high) and a shelf against a wall; objects near their "
     "edges and backs, regions on them and on the floor",
     build_furniture},
    {"clutter", "cubes standing in the only doorway, clutter inside the goal region",
     build_clutter},
    {"conflicts",
     "a held object and a blocker for the single hand, or goals into a dead-end "
     "alcove listed in the order that blocks it",
     build_conflicts},
    {"occupied_goal",
     "a goal region (floor or table) that only one object fits, occupied by "
     "another that must move first",
     build_occupied_goal},
    {"movers",
     "a cart that crosses the route, or stops on the route or on the goal region "
     "for a while",
     build_movers},
    {"parked_mover", "a cart parks for good in the only doorway: unachievable, naming the route",
     build_parked_mover},
    {"faults", "a grasp that fails, an object that slips, or an arm that breaks", build_faults},
    {"events", "objects taken, put back elsewhere or added while the robot works", build_events},
}};

}  // namespace

std::span<const SceneFamily> scene_families() {
  return kFamilies;
}

const SceneFamily* find_scene_family(std::string_view name) {
  for (const auto& f : kFamilies) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

}  // namespace pabt::generate
