#include "planner/manipulation/manipulation_context.hpp"

#include "planner/manipulation/place_geometry.hpp"

namespace pabt::planner::manipulation {

ManipulationContext::ManipulationContext(world::Simulation& sim, DomainParams params)
    : sim_(sim),
      params_(params),
      rng_(params.seed),
      battery_(sim, params_),
      query_seeds_(params.seed),
      checker_(sim, params_, meter_),
      routes_(sim, params_, places_, checker_, meter_, query_seeds_),
      reach_(sim, params_, places_, checker_, meter_, query_seeds_, routes_),
      binder_(sim, params_, places_, checker_, meter_, routes_, reach_, rng_) {}

void ManipulationContext::advance(double dt) {
  sim_.advance(dt);
  battery_.update();
}

std::optional<std::size_t> ManipulationContext::arm_index(std::string_view arm) const {
  return sim_.robot().find_arm(arm);
}

bool ManipulationContext::is_place(std::string_view place) const {
  return place_point(place).has_value();
}

std::optional<Eigen::Vector3d> ManipulationContext::place_point(std::string_view place) const {
  return manipulation::place_point(sim_, places_, place);
}

world::IgnoreSet ManipulationContext::place_bodies(std::string_view place) const {
  return manipulation::place_bodies(sim_, places_, place);
}

}  // namespace pabt::planner::manipulation
