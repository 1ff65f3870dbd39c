#include "planner/manipulation/make_room.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "planner/manipulation/arm_actions.hpp"
#include "planner/manipulation/domain_literals.hpp"
#include "planner/sampling/placement_sampler.hpp"

namespace pabt::planner::manipulation {

namespace {

// Bodies a check for occupants leaves out: everything but objects, the object to be placed,
// and what the grippers hold (a lifted occupant is no longer where it stood).
world::IgnoreSet all_but_resting_objects(ManipulationContext& ctx, const std::string& object) {
  world::IgnoreSet ignore{object};
  ignore.add(world::BodyCategory::Furniture)
      .add(world::BodyCategory::Mover)
      .add(world::BodyCategory::Robot);
  for (const world::ArmModel& arm : ctx.sim().robot().arms()) {
    if (const auto held = ctx.sim().held_object(arm.name)) ignore.add(*held);
  }
  return ignore;
}

const Place* bound_placement(ManipulationContext& ctx, const std::string& placement) {
  const Place* p = ctx.places().find(placement);
  return p != nullptr && p->kind == PlaceKind::Placement ? p : nullptr;
}

// The objects that `shape` at `pose` overlaps, apart from those `ignore` leaves out, in the
// world's order of names.
std::vector<std::string> occupants_at(ManipulationContext& ctx, const world::Shape& shape,
                                      const Eigen::Isometry3d& pose,
                                      const world::IgnoreSet& ignore) {
  const world::CollisionScene& scene = ctx.sim().collision_scene();
  std::vector<std::string> out;
  if (scene.shape_free(shape, pose, ignore)) return out;
  const std::vector<std::string> names = ctx.sim().object_names();
  for (const std::string& candidate : names) {
    if (ignore.ignores_name(candidate)) continue;
    world::IgnoreSet only = ignore;
    for (const std::string& other : names) {
      if (other != candidate) only.add(other);
    }
    if (!scene.shape_free(shape, pose, only)) out.push_back(candidate);
  }
  return out;
}

}  // namespace

std::optional<std::string> placement_occupant(ManipulationContext& ctx, const std::string& object,
                                              const std::string& placement) {
  const Place* p = bound_placement(ctx, placement);
  if (p == nullptr || !ctx.sim().object_exists(object)) return std::nullopt;
  const auto occupants = occupants_at(ctx, ctx.sim().object_spec(object).shape, p->pose,
                                      all_but_resting_objects(ctx, object));
  if (occupants.empty()) return std::nullopt;
  return occupants.front();
}

bool room_for(ManipulationContext& ctx, const std::string& object, const std::string& placement) {
  const Place* p = bound_placement(ctx, placement);
  if (p == nullptr || !ctx.sim().object_exists(object)) return false;
  return ctx.sim().collision_scene().shape_free(ctx.sim().object_spec(object).shape, p->pose,
                                                all_but_resting_objects(ctx, object));
}

std::optional<Eigen::Isometry3d> sample_placement_making_room(ManipulationContext& ctx,
                                                              const std::string& object,
                                                              const world::RegionSpec& region,
                                                              std::string* why_not) {
  if (!ctx.sim().object_exists(object)) {
    if (why_not != nullptr) *why_not = "'" + object + "' does not exist";
    return std::nullopt;
  }
  const world::Shape& shape = ctx.sim().object_spec(object).shape;
  world::IgnoreSet furniture_only{object};
  furniture_only.add(world::BodyCategory::Robot).add(world::BodyCategory::Object);
  const world::CollisionScene& scene = ctx.sim().collision_scene();
  const PlacementValidity fits = [&](const world::Shape& s, const Eigen::Isometry3d& pose) {
    return scene.shape_free(s, pose, furniture_only);
  };
  PlacementOptions options;
  options.max_tries = static_cast<std::size_t>(ctx.params().placement_tries);
  options.count = ctx.params().make_room_candidates;
  const auto samples = sample_placement(shape, region, fits, ctx.rng(), options);
  if (!samples.found()) {
    if (why_not != nullptr) *why_not = "even with the region emptied: " + samples.failure_reason;
    return std::nullopt;
  }
  // Fewest occupants first; among equals the first found, so that a seed repeats.
  const world::IgnoreSet resting = all_but_resting_objects(ctx, object);
  std::size_t best = 0, fewest = SIZE_MAX;
  for (std::size_t i = 0; i < samples.values.size(); ++i) {
    const std::size_t n = occupants_at(ctx, shape, samples.values[i], resting).size();
    if (n < fewest) {
      fewest = n;
      best = i;
    }
  }
  return samples.values[best];
}

bool clear_of_emptied_placements(const ManipulationContext& ctx, const Eigen::Vector2d& centre) {
  const auto& bound = ctx.places().bound();
  return std::none_of(bound.begin(), bound.end(), [&](const auto& entry) {
    const Place& p = entry.second;
    return p.room_made &&
           (centre - p.pose.translation().head<2>()).norm() < ctx.params().make_room_clearance;
  });
}

bool keeps_room_clear(const ManipulationContext& ctx, const std::string& occupant,
                      const Eigen::Vector2d& centre) {
  if (!clear_of_emptied_placements(ctx, centre)) return false;
  const Eigen::Vector3d& size = ctx.sim().object_spec(occupant).shape.size;
  const double r = 0.5 * std::hypot(size.x(), size.y());
  return std::none_of(ctx.sim().spec().regions.begin(), ctx.sim().spec().regions.end(),
                      [&](const world::RegionSpec& region) {
                        return centre.x() > region.min.x() - r && centre.x() < region.max.x() + r &&
                               centre.y() > region.min.y() - r && centre.y() < region.max.y() + r;
                      });
}

ActionTemplate make_room_template(ManipulationContext& ctx) {
  return {
      .name = "MakeRoom",
      .instantiate = [&ctx](const Literal& goal) -> Instances {
        const std::string& object = goal.args[0];
        const std::string& placement = goal.args[1];
        const Place* p = bound_placement(ctx, placement);
        if (p == nullptr) return Instances::none("'" + placement + "' is not a bound placement");
        const auto occupant = placement_occupant(ctx, object, placement);
        if (!occupant) {
          return Instances::none("nothing rests where '" + object + "' goes at '" + placement +
                                 "'");
        }
        std::vector<ActionInstance> out;
        for (std::size_t a = 0; a < ctx.sim().robot().arms().size(); ++a) {
          const std::string& arm = ctx.sim().robot().arm(a).name;
          PutDownAction::SpotFilter clear = [&ctx, occupant = *occupant](const Eigen::Vector2d& c) {
            return keeps_room_clear(ctx, occupant, c);
          };
          out.push_back(
              {.name =
                   "MakeRoom(" + arm + ", " + *occupant + ", " + object + ", " + placement + ")",
               .template_name = "MakeRoom",
               .preconditions = {lit("arm_ok", {arm}), lit("holding", {arm, *occupant})},
               .adds = released(ctx, *occupant,
                                {lit("room_for", {object, placement}), lit("hand_empty", {arm})}),
               .deletes = {lit("holding", {arm, *occupant})},
               .cost = 4.0 + 0.1 * static_cast<double>(a),
               .make_action = [&ctx, a, occupant = *occupant,
                               clear]() -> std::unique_ptr<bt::Action> {
                 return std::make_unique<PutDownAction>(ctx, a, occupant, clear);
               },
               .args = {arm, *occupant, object, placement}});
        }
        return out;
      },
      .doc =
          "Carry an object that rests where another is to be placed to a spot that "
          "blocks nothing.",
      .params = {{"arm", "arm"}, {"occupant", "object"}, {"object", "object"}, {"place", "place"}},
      .adds = {lit("room_for", {"object", "place"})}};
}

}  // namespace pabt::planner::manipulation
